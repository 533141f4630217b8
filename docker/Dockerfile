# syntax=docker/dockerfile:1
# Ghostball's images, one file with two final targets (see docker/README.md):
#   docker build -f docker/Dockerfile --target server -t ghostball-server .
#   docker build -f docker/Dockerfile --target agent  -t ghostball-agent  .
# The build context is the repository root; docker/Dockerfile.dockerignore keeps build trees out.

# --- build: the toolchain and -dev packages, compiles the two executables (release preset flags)
FROM debian:12 AS build
# Versions come from Debian 12's archive (the same packages scripts/setup.sh installs, minus
# clang, which only the fuzz build needs).
# hadolint ignore=DL3008
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      cmake ninja-build g++ pkg-config \
      libeigen3-dev libgsl-dev libboost-dev nlohmann-json3-dev libspdlog-dev catch2 libcli11-dev \
      libsqlite3-dev libsodium-dev libxmlrpc-c++8-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
 && cmake --build /build --target ghostball-server ghostball-agent \
 && install -D -m 0755 /build/server-sim/ghostball-server /out/ghostball-server \
 && install -D -m 0755 /build/agent/client/ghostball-agent /out/ghostball-agent

# --- runtime: only the shared libraries the executables link (ldd on the release build)
FROM debian:12-slim AS runtime
# hadolint ignore=DL3008
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libgsl27 libgslcblas0 libspdlog1.10 libfmt9 libxmlrpc-c++8v5 libxmlrpc-core-c3 \
      libsqlite3-0 libsodium23 \
 && rm -rf /var/lib/apt/lists/* \
 && groupadd --system --gid 10001 ghostball \
 && useradd --system --uid 10001 --gid ghostball --home-dir /data --shell /usr/sbin/nologin ghostball \
 && mkdir -p /data \
 && chown ghostball:ghostball /data

# --- server: the JSON protocol on 4590, HTTP (viewer, /api/health, FastFiz's /api.pl) on 8080,
# the SQLite records in the /data volume.
FROM runtime AS server
COPY --from=build /out/ghostball-server /usr/local/bin/ghostball-server
USER ghostball
WORKDIR /data
VOLUME ["/data"]
EXPOSE 4590 8080
ENTRYPOINT ["ghostball-server"]
CMD ["serve", "--db", "/data/ghostball.db", "--host", "0.0.0.0", "--port", "4590", \
     "--http-port", "8080", "--http-address", "0.0.0.0", "--no-admin"]

# --- agent: one player; arguments are ghostball-agent's (--host/--port, or --xmlrpc URL).
FROM runtime AS agent
COPY --from=build /out/ghostball-agent /usr/local/bin/ghostball-agent
USER ghostball
WORKDIR /data
ENTRYPOINT ["ghostball-agent"]
CMD ["--help"]
