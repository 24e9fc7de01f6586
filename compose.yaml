# Redis, the coordinator (the course service) and two workers on one Docker host: the shape of
# a deployment over several machines (docs/distributed.md), to try it out or to serve a course
# from one bigger machine.
#
#   export QUADGRADER_BROKER_PASSWORD=$(openssl rand -hex 24)
#   mkdir -p course && cp your course file, scenarios (hidden ones too), roster into course/
#   docker compose up -d --build
#
# The course directory is mounted into the coordinator only: the workers get each
# submission and its scenarios in the tasks, never the hidden files on disk.
services:
  redis:
    image: redis:7-bookworm
    command: ["sh", "-c", "exec redis-server --requirepass \"$$QUADGRADER_BROKER_PASSWORD\" --appendonly yes --appendfsync everysec"]
    environment:
      QUADGRADER_BROKER_PASSWORD: ${QUADGRADER_BROKER_PASSWORD:?set QUADGRADER_BROKER_PASSWORD}
    volumes:
      - redis-data:/data
    # no ports: published: only the services of this file reach it, on compose's own network
    restart: unless-stopped

  coordinator:
    build: .
    entrypoint: ["/opt/quadgrader/.venv/bin/python", "-I", "-m", "grader", "queue"]
    command: ["--course", "/course/course.yaml", "--broker", "redis://redis:6379/0"]
    working_dir: /course
    environment:
      QUADGRADER_BROKER_PASSWORD: ${QUADGRADER_BROKER_PASSWORD:?set QUADGRADER_BROKER_PASSWORD}
    volumes:
      - ./course:/course
    depends_on: [redis]
    restart: unless-stopped

  # one CPU each, by cpuset: a worker pins each grading to a CPU it may use, and a CPU quota
  # (cpus:) alone would leave both containers the same CPUs to pin to
  worker-1: &worker
    build: .
    command: ["--broker", "redis://redis:6379/0", "--concurrency", "1"]
    environment:
      QUADGRADER_BROKER_PASSWORD: ${QUADGRADER_BROKER_PASSWORD:?set QUADGRADER_BROKER_PASSWORD}
    cpuset: "0"
    mem_limit: 2g
    depends_on: [redis]
    restart: unless-stopped

  worker-2:
    <<: *worker
    cpuset: "1"

volumes:
  redis-data:
