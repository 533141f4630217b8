# Ghostball's images, one file with two final targets (see docker/README.md):
#   docker build -f docker/Dockerfile --target server -t ghostball-server .
#   docker build -f docker/Dockerfile --target agent  -t ghostball-agent  .
# The build context is the repository root; the root's .dockerignore keeps build trees out.
# Works with BuildKit and with the classic builder (DOCKER_BUILDKIT=0), which
# scripts/docker-smoke.sh uses.

# --- build: the toolchain and -dev packages, compiles the two executables (release preset flags)
FROM debian:12 AS build
# Versions come from Debian 12's archive (the same packages scripts/setup.sh installs, minus
# clang, which only the fuzz build needs).
# hadolint ignore=DL3008
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      cmake ninja-build g++ pkg-config \
      libeigen3-dev libgsl-dev libboost-dev nlohmann-json3-dev libspdlog-dev catch2 libcli11-dev \
      libsqlite3-dev libsodium-dev libxmlrpc-c++8-dev zlib1g-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# Only what CMake configures (every directory the top CMakeLists.txt adds), so that editing
# docs/, docker/ or scripts/ does not invalidate the compile step's cache.
COPY CMakeLists.txt CMakePresets.json ./
COPY physics/ physics/
COPY rules/ rules/
COPY protocol/ protocol/
COPY agent/ agent/
COPY server-sim/ server-sim/
COPY cli/ cli/
COPY tests/ tests/
COPY bench/ bench/
COPY cmake/ cmake/
# Parallel compile jobs (empty: Ninja's default, the CPU count + 2).
ARG JOBS=
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGHOSTBALL_PYTHON=OFF \
 && cmake --build /build --target ghostball-server ghostball-agent ${JOBS:+-j "$JOBS"}
# Each image's whole file system: the executable (stripped) and the shared libraries it loads,
# found with ldd, nothing else (docker/rootfs.sh). The server's adds bash for its health check;
# the agent's the jpool planner's parameter file (the built-in defaults, as a file to copy and
# edit for --params; the stored breaks are compiled in).
COPY docker/rootfs.sh /usr/local/lib/ghostball/rootfs.sh
RUN bash /usr/local/lib/ghostball/rootfs.sh /out/server /build/server-sim/ghostball-server /bin/bash \
 && bash /usr/local/lib/ghostball/rootfs.sh /out/agent /build/agent/client/ghostball-agent \
 && install -D -m 0644 agent/planner/default_params.json \
      /out/agent/usr/local/share/ghostball/planner/default_params.json \
 && install -d -m 0755 /out/data

# --- server: the JSON protocol on 4590, HTTP (viewer, /api/health, FastFiz's /api.pl) on 8080,
# the SQLite records in the /data volume, as the unprivileged user ghostball (10001).
FROM scratch AS server
COPY --from=build /out/server/ /
COPY --from=build --chown=10001:10001 /out/data /data
USER 10001:10001
WORKDIR /data
VOLUME ["/data"]
EXPOSE 4590 8080
ENTRYPOINT ["/usr/local/bin/ghostball-server"]
CMD ["serve", "--db", "/data/ghostball.db", "--host", "0.0.0.0", "--port", "4590", \
     "--http-port", "8080", "--http-address", "0.0.0.0", "--no-admin"]

# --- agent: one player; arguments are ghostball-agent's (--host/--port, or --xmlrpc URL).
FROM scratch AS agent
COPY --from=build /out/agent/ /
COPY --from=build --chown=10001:10001 /out/data /data
USER 10001:10001
WORKDIR /data
ENTRYPOINT ["/usr/local/bin/ghostball-agent"]
CMD ["--help"]
