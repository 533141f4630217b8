# The match of compose.yaml on the host's network (docker/README.md), for an engine without a
# bridge network (a dockerd run with --bridge=none --iptables=false, as scripts/docker-smoke.sh
# does) or when the server should just listen on the host. Every service uses the host's
# network stack: the server listens on 127.0.0.1 only, the agents reach it there, and the
# ports are chosen with variables (two matches on one host need different ones).
#   GHOSTBALL_PORT=4590 GHOSTBALL_HTTP_PORT=8080 \
#     docker-compose -f docker/compose.host.yaml -p ghostball up -d
# Valid for Compose v1 (Debian's docker-compose 1.29) and v2; no top-level `name:` (1.29
# rejects it), the project name is given with -p.
x-agent: &agent
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: agent
    network: host
  image: ghostball-agent:latest
  network_mode: host
  # A failed agent (e.g. the server gone for good) is started again; killing the server makes
  # neither exit: both agents retry until it is back.
  restart: on-failure
  # After `match` has scheduled the match and created alice and bob with their passwords.
  depends_on:
    server:
      condition: service_healthy
    match:
      condition: service_completed_successfully

services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: server
      network: host
    image: ghostball-server:latest
    network_mode: host
    restart: unless-stopped
    volumes:
      - ghostball-data:/data
    command: ["serve", "--db", "/data/ghostball.db",
              "--host", "${GHOSTBALL_ADDRESS:-127.0.0.1}", "--port", "${GHOSTBALL_PORT:-4590}",
              "--http-address", "${GHOSTBALL_ADDRESS:-127.0.0.1}",
              "--http-port", "${GHOSTBALL_HTTP_PORT:-8080}", "--no-admin"]
    healthcheck:
      # The slim image has no curl; bash's /dev/tcp checks that the HTTP port accepts.
      test: ["CMD", "bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/${GHOSTBALL_HTTP_PORT:-8080}"]
      interval: 2s
      timeout: 2s
      retries: 15

  # Schedules the match in the database the server watches, then exits. alice and bob do not
  # exist yet: create-match creates them with the passwords the agents log in with, taken from
  # the environment (an agent is never claimable by whoever registers first).
  match:
    image: ghostball-server:latest
    network_mode: host
    volumes:
      - ghostball-data:/data
    depends_on:
      server:
        condition: service_healthy
    command: ["create-match", "--db", "/data/ghostball.db", "--games", "${GHOSTBALL_GAMES:-4}",
              "--clock", "${GHOSTBALL_CLOCK:-600}", "alice", "bob",
              "--credential", "alice=ALICE_PASSWORD", "--credential", "bob=BOB_PASSWORD"]
    environment:
      ALICE_PASSWORD: "${ALICE_PASSWORD:-alice-secret}"
      BOB_PASSWORD: "${BOB_PASSWORD:-bob-secret}"
    restart: "no"

  # alice plays the jpool planner with the parameter file the image carries (the built-in
  # defaults as a file: a copy to edit for other play styles), at most 2 s per decision.
  alice:
    <<: *agent
    command: ["--host", "127.0.0.1", "--port", "${GHOSTBALL_PORT:-4590}", "--name", "alice",
              "--password", "${ALICE_PASSWORD:-alice-secret}",
              "--player", "${ALICE_PLAYER:-jpool}",
              "--params", "/usr/local/share/ghostball/planner/default_params.json",
              "--max-think", "${ALICE_MAX_THINK:-2}"]

  # bob speaks FastFiz's XML-RPC API, as an old FastFiz client would.
  bob:
    <<: *agent
    command: ["--xmlrpc", "http://127.0.0.1:${GHOSTBALL_HTTP_PORT:-8080}/api.pl",
              "--name", "bob", "--password", "${BOB_PASSWORD:-bob-secret}",
              "--player", "${BOB_PLAYER:-greedy}", "--seed", "2"]

volumes:
  ghostball-data:
