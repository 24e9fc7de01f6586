# The quadgrader worker: `grader worker` on Debian, installed by the project's own .ci/install.
#
#   docker build -t quadgrader-worker .
#   docker run -d -e QUADGRADER_BROKER_PASSWORD quadgrader-worker --broker redis://BROKER:6379/0
#
# Docker's default settings are enough (no --privileged): inside the container bubblewrap gets
# no namespaces, so the sandbox's container layer set isolates the student's code, with the
# image's file modes as the boundary (grader/gradescope/harden.sh, run here and again at each
# start for what the container mounts afresh). The worker's startup probe checks them and
# refuses to serve if any is wrong. .dockerignore keeps out .git, the hidden scenarios, the
# answer key and every other submission: a task brings what it grades (docs/distributed.md).
FROM debian:bookworm-slim

ENV DEBIAN_FRONTEND=noninteractive PYTHONDONTWRITEBYTECODE=1
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends python3 python3-venv ca-certificates \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /opt/quadgrader
COPY . .
# the same install as CI's and a developer's: Debian packages, .venv, the report library
RUN bash .ci/install && rm -rf /var/lib/apt/lists/* /root/.cache /root/.npm \
 && bash grader/gradescope/harden.sh /opt/quadgrader --system

ENTRYPOINT ["bash", "/opt/quadgrader/docker/worker-entrypoint.sh"]
CMD ["--help"]
