"""Grading beyond one machine: ``grader worker`` processes fed through a Celery broker (Redis).

Without a broker nothing here is imported: ``grader grade`` grades on the local process
pool as it always has. With ``--broker URL`` the coordinator (the command that grades,
or the course service) packs each submission's snapshot and the scenario files into a
JSON task (grader.distributed.payload), sends it through the broker, and writes what
comes back exactly as the local pool writes it (grader.distributed.coordinator): it stays
the only writer of results.json, the reports, the class page and the database. A worker
(grader.distributed.worker) checks every hash, grades in today's sandbox and answers with
results.json and the report's files.

Modules: broker (the Celery app, the URL and its password, the sentences for a broker that
cannot be reached), payload (what a task and its answer carry), worker (the task a
worker runs), coordinator (dispatch, collection, deduplication).
"""
