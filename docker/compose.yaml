# A server and two agents playing a match (docker/README.md):
#   docker compose -f docker/compose.yaml -p ghostball up --build
# (docker/compose.host.yaml: the same match on the host's network, for an engine without
# bridge networking.)
# The records are in the ghostball-data volume; the viewer (and FastFiz's /api.pl) on
# http://localhost:8080/, the JSON agent protocol on localhost:4590.
x-agent: &agent
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: agent
  image: ghostball-agent:latest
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
    image: ghostball-server:latest
    restart: unless-stopped
    volumes:
      - ghostball-data:/data
    ports:
      - "${GHOSTBALL_PORT:-4590}:4590"       # JSON agent protocol
      - "${GHOSTBALL_HTTP_PORT:-8080}:8080"  # viewer, /api/health, FastFiz XML-RPC /api.pl
    healthcheck:
      # The slim image has no curl; bash's /dev/tcp checks that the HTTP port accepts.
      test: ["CMD", "bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080"]
      interval: 2s
      timeout: 2s
      retries: 15

  # Schedules the match in the database the server watches, then exits. alice and bob do not
  # exist yet: create-match creates them with the passwords the agents log in with, taken from
  # the environment (an agent is never claimable by whoever registers first).
  match:
    image: ghostball-server:latest
    volumes:
      - ghostball-data:/data
    depends_on:
      server:
        condition: service_healthy
    command: ["create-match", "--db", "/data/ghostball.db", "--games", "${GHOSTBALL_GAMES:-4}",
              "--clock", "600", "alice", "bob",
              "--credential", "alice=ALICE_PASSWORD", "--credential", "bob=BOB_PASSWORD"]
    environment:
      ALICE_PASSWORD: "${ALICE_PASSWORD:-alice-secret}"
      BOB_PASSWORD: "${BOB_PASSWORD:-bob-secret}"
    restart: "no"

  # alice plays the jpool planner with the parameter file the image carries (the built-in
  # defaults as a file: a copy to edit for other play styles), at most 2 s per decision.
  alice:
    <<: *agent
    command: ["--host", "server", "--port", "4590", "--name", "alice",
              "--password", "${ALICE_PASSWORD:-alice-secret}",
              "--player", "${ALICE_PLAYER:-jpool}",
              "--params", "/usr/local/share/ghostball/planner/default_params.json",
              "--max-think", "${ALICE_MAX_THINK:-2}"]

  # bob speaks FastFiz's XML-RPC API, as an old FastFiz client would.
  bob:
    <<: *agent
    command: ["--xmlrpc", "http://server:8080/api.pl", "--name", "bob",
              "--password", "${BOB_PASSWORD:-bob-secret}", "--player", "${BOB_PLAYER:-greedy}",
              "--seed", "2"]

volumes:
  ghostball-data:
