#!/usr/bin/env bash
# CI smoke of docker/: builds both images and plays a match in containers (issue 20).
#
# Runs as root on a Debian 12 host with nothing but Debian's packages and no registry: a dockerd
# of its own (own socket, data and exec roots, no iptables, no bridge: containers use the host's
# network), a base image made with debootstrap from the mirror apt already uses, the classic
# builder (BuildKit would pull its frontend image). Then:
#   build the build stage and the server and agent targets; check the images' files; play a
#   4-game match with docker/compose.host.yaml (alice on the JSON protocol with the jpool
#   planner and the image's parameter file, bob on FastFiz's XML-RPC API), free loopback
#   ports, the records on a named volume; SIGKILL the server container after the first
#   finished game and start it again on the same volume; require all 4 games finished in
#   `ghostball-server results`; export a game; GET /api/health from the host; print image
#   sizes, layers and the time of every step; with a configured build/release, install its
#   Debian package (cpack) on a fresh debian:12 and use it. docker/README.md lists the steps.
# Any failing step fails the script; the EXIT trap removes the containers and the volume and
# stops the daemon by its PID.
#
# The base image and the daemon's data root (images, build cache) are kept in
# $GHOSTBALL_DOCKER_CACHE (default /var/cache/ghostball-docker, outside the clone), so a second
# run on the same machine skips debootstrap and reuses unchanged layers (about 1 GB on disk).
# A run on a fresh machine does everything.
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"

cache="${GHOSTBALL_DOCKER_CACHE:-/var/cache/ghostball-docker}"
games=4
# Debian's client: the daemon is Debian's dockerd 20.10; another `docker` earlier on PATH may be
# a newer client that speaks a newer API.
docker_cli=/usr/bin/docker
compose_cli=/usr/bin/docker-compose
compose_file="$repo/docker/compose.host.yaml"
project=ghostball-smoke
# Build logs, container logs, the results table and the exported game, for the CI log's reader.
logs="$repo/build/docker-smoke"

# --- timing: every step is timed; the table is printed at the end, also after a failure
declare -a step_names=() step_secs=()
current_step=""
step() {  # step NAME COMMAND...: runs COMMAND, records its wall time
  local name="$1"
  shift
  current_step="$name"
  echo "docker-smoke: --- $name" >&2
  local t0="${EPOCHREALTIME/./}"
  "$@"
  local t1="${EPOCHREALTIME/./}"
  step_names+=("$name")
  step_secs+=("$(((t1 - t0) / 100000))")  # tenths of a second
  current_step=""
}
print_times() {
  local i total=0
  echo "docker-smoke: step times"
  for i in "${!step_names[@]}"; do
    printf '  %-44s %6d.%d s\n' "${step_names[$i]}" "$((step_secs[i] / 10))" "$((step_secs[i] % 10))"
    total=$((total + step_secs[i]))
  done
  printf '  %-44s %6d.%d s\n' "total" "$((total / 10))" "$((total % 10))"
}

# --- dependencies (the CI machine is fresh): Debian's engine, compose 1.29, debootstrap, curl
install_packages() {
  local p missing=()
  for p in docker.io docker-compose debootstrap curl; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "docker-smoke: docker.io docker-compose debootstrap curl already installed"
    return
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "docker-smoke: installed ${missing[*]}"
}

# The first URI apt uses for Debian's main suite `$1` (bookworm) or its security suite
# (`$1-security`), from the deb822 .sources files or one-line sources.list entries. Read at run
# time so that no mirror is written down here.
apt_mirror() {
  local suite="$1" f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    # Paragraph mode: one stanza per record; the stanza must list exactly this suite.
    awk -v suite="$suite" 'BEGIN { RS = ""; FS = "\n" }
      {
        uri = ""; hit = 0; deb = 0
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^URIs:/) { v = $i; sub(/^URIs:[ \t]*/, "", v); split(v, u, /[ \t]+/); uri = u[1] }
          if ($i ~ /^Suites:/) { n = split($i, s, /[ \t]+/); for (k = 2; k <= n; k++) if (s[k] == suite) hit = 1 }
          if ($i ~ /^Types:/ && $i ~ /(^|[ \t])deb([ \t]|$)/) deb = 1
          if ($i ~ /^Enabled:[ \t]*no/) { hit = 0 }
        }
        if (hit && deb && uri != "") { print uri; exit }
      }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    # "deb [options] URI SUITE COMPONENTS..."
    awk -v suite="$suite" '$1 == "deb" {
        i = 2; if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
        if ($(i + 1) == suite) { print $i; exit } }' "$f"
  done
}

# --- our own dockerd
run_dir=""
dockerd_pid=""
docker() { "$docker_cli" "$@"; }
compose() { "$compose_cli" -f "$compose_file" -p "$project" "$@"; }

stop_pid() {  # stop_pid PID SECONDS: SIGTERM, then SIGKILL after SECONDS
  local pid="$1" wait="$2" i
  kill -TERM "$pid" 2>/dev/null || return 0
  for ((i = 0; i < wait * 10; i++)); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  echo "docker-smoke: PID $pid still running after ${wait}s; SIGKILL" >&2
  kill -KILL "$pid" 2>/dev/null || true
}

start_dockerd() {
  mkdir -p "$cache/root"
  # A daemon left running on this data root by an interrupted run (its pidfile names it, its
  # command line names our data root) would keep ours from starting: stop that one PID.
  local old
  old="$(cat "$cache/dockerd.pid" 2>/dev/null || true)"
  if [ -n "$old" ] && tr '\0' ' ' <"/proc/$old/cmdline" 2>/dev/null | grep -qF -- "--data-root $cache/root"; then
    echo "docker-smoke: stopping dockerd $old left by an earlier run" >&2
    stop_pid "$old" 30
  fi
  # Short path: containerd's and the daemon's unix sockets live under the exec root.
  run_dir="$(mktemp -d /tmp/ghostball-dockerd.XXXXXX)"
  export DOCKER_HOST="unix://$run_dir/docker.sock"
  # niced: image builds (their compile step) run as the daemon's children.
  nice -n 10 dockerd --data-root "$cache/root" --exec-root "$run_dir/exec" \
    -H "$DOCKER_HOST" --pidfile "$cache/dockerd.pid" \
    --iptables=false --ip6tables=false --bridge=none >"$run_dir/dockerd.log" 2>&1 &
  dockerd_pid=$!
  local i
  for ((i = 0; i < 120; i++)); do
    if docker version >/dev/null 2>&1; then
      echo "docker-smoke: dockerd $dockerd_pid up ($(docker version -f '{{.Server.Version}}'), storage $(docker info -f '{{.Driver}}'))"
      return
    fi
    kill -0 "$dockerd_pid" 2>/dev/null || break
    sleep 0.5
  done
  tail -n 30 "$run_dir/dockerd.log" >&2
  echo "docker-smoke: dockerd did not come up" >&2
  return 1
}

# Diagnostics only, so it never fails a step: the match's containers (by the compose project's
# label; a `run --rm` container still being removed by the daemon has no logs to read, which
# once failed "compose down" with "configured logging driver does not support reading").
save_container_logs() {
  local c name
  for c in $(timeout 20 "$docker_cli" ps -aq --filter "label=com.docker.compose.project=$project" 2>/dev/null); do
    name="$(timeout 10 "$docker_cli" inspect -f '{{.Name}}' "$c" 2>/dev/null | tr -d /)" || true
    [ -n "$name" ] || continue
    timeout 30 "$docker_cli" logs "$c" >"$logs/$name.log" 2>&1 ||
      echo "docker-smoke: no logs from $name (exit $?)" >>"$logs/$name.log"
  done
  return 0
}

cleanup() {
  local rc=$? t0="${EPOCHREALTIME/./}"
  set +e
  trap - EXIT
  if [ $rc -ne 0 ]; then
    echo "docker-smoke: FAILED (exit $rc) in step: ${current_step:-?}" >&2
    if [ -n "$dockerd_pid" ] && [ -S "$run_dir/docker.sock" ]; then
      # The containers' last words, for the CI log.
      for c in $(timeout 20 "$docker_cli" ps -aq 2>/dev/null); do
        echo "docker-smoke: --- last lines of $(timeout 10 "$docker_cli" inspect -f '{{.Name}}' "$c")" >&2
        timeout 20 "$docker_cli" logs --tail 25 "$c" 2>&1 | sed 's/^/  /' >&2
      done
      echo "docker-smoke: whole logs in $logs" >&2
    fi
  fi
  if [ -n "$dockerd_pid" ]; then
    save_container_logs
    # Our daemon holds only what this script made: remove every container, then the volume.
    timeout 60 "$compose_cli" -f "$compose_file" -p "$project" down -v --timeout 5 >/dev/null 2>&1
    local ids
    ids="$(timeout 20 "$docker_cli" ps -aq 2>/dev/null)"
    [ -z "$ids" ] || timeout 60 "$docker_cli" rm -f $ids >/dev/null 2>&1
    timeout 30 "$docker_cli" volume rm -f "${project}_ghostball-data" >/dev/null 2>&1
    # Old builds' layers, now untagged, would pile up in the cache.
    timeout 120 "$docker_cli" image prune -f >/dev/null 2>&1
    stop_pid "$dockerd_pid" 30
    wait "$dockerd_pid" 2>/dev/null
    echo "docker-smoke: dockerd $dockerd_pid stopped"
  fi
  if [ -n "$run_dir" ]; then
    # The daemon leaves its network namespace's bind mount behind in the exec root.
    awk -v d="$run_dir/" 'index($2, d) == 1 { print $2 }' /proc/mounts | sort -r |
      while read -r m; do umount -l "$m"; done
    rm -rf "$run_dir"
  fi
  step_names+=("cleanup (containers, prune, stop dockerd)")
  step_secs+=("$(((${EPOCHREALTIME/./} - t0) / 100000))")
  print_times
  exit $rc
}
trap cleanup EXIT
# A CI timeout or ^C still cleans up: exit, so that the EXIT trap runs.
trap 'exit 143' TERM
trap 'exit 130' INT

# --- the base images debian:12 and debian:12-slim, from Debian's packages
make_rootfs() {
  local rootfs="$cache/bookworm-minbase" tmp="$cache/bookworm-minbase.tmp" mirror security
  if [ -f "$rootfs/.complete" ]; then
    echo "docker-smoke: base root file system cached in $rootfs"
    return
  fi
  mirror="$(apt_mirror bookworm | head -n 1)"
  security="$(apt_mirror bookworm-security | head -n 1)"
  [ -n "$mirror" ] || { echo "docker-smoke: no Debian bookworm mirror in apt's sources" >&2; return 1; }
  rm -rf "$tmp"
  nice -n 10 debootstrap --variant=minbase bookworm "$tmp" "$mirror" >"$cache/debootstrap.log" 2>&1 || {
    tail -n 20 "$cache/debootstrap.log" >&2
    return 1
  }
  # What an image must not carry: the downloaded packages, the package lists, this host's
  # name and resolver (the engine provides both at run time).
  rm -rf "$tmp"/var/cache/apt/archives/*.deb "$tmp"/var/cache/apt/*.bin "$tmp"/var/lib/apt/lists/*
  : >"$tmp/etc/hostname"
  : >"$tmp/etc/resolv.conf"
  # The same suites Debian's own images list: the release, its updates and its security fixes.
  rm -f "$tmp/etc/apt/sources.list"
  {
    printf 'Types: deb\nURIs: %s\nSuites: bookworm bookworm-updates\nComponents: main\n' "$mirror"
    printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
    if [ -n "$security" ]; then
      printf '\nTypes: deb\nURIs: %s\nSuites: bookworm-security\nComponents: main\n' "$security"
      printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
    fi
  } >"$tmp/etc/apt/sources.list.d/debian.sources"
  # Packages installed in an image leave no .deb behind (as in Debian's images).
  printf '%s\n' 'DPkg::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };' \
    'APT::Update::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };' \
    'Dir::Cache::pkgcache ""; Dir::Cache::srcpkgcache "";' >"$tmp/etc/apt/apt.conf.d/docker-clean"
  touch "$tmp/.complete"
  mv "$tmp" "$rootfs"
}

import_base() {
  local rootfs="$cache/bookworm-minbase" slim="$run_dir/slim"
  if docker image inspect debian:12 debian:12-slim >/dev/null 2>&1; then
    echo "docker-smoke: debian:12 and debian:12-slim already in the daemon"
    return
  fi
  tar -C "$rootfs" --exclude=./.complete -c . | docker import - debian:12 >/dev/null
  # slim, like Debian's own: no documentation (but the copyright files), manual pages or
  # translations, and dpkg told to leave them out of every package installed later.
  cp -a "$rootfs" "$slim"
  rm -f "$slim/.complete"
  find "$slim/usr/share/doc" -mindepth 1 ! -type d ! -name copyright -delete
  find "$slim/usr/share/locale" -mindepth 1 -maxdepth 1 ! -name locale.alias -exec rm -rf {} +
  rm -rf "$slim"/usr/share/man/* "$slim"/usr/share/info/* "$slim"/usr/share/groff/* \
    "$slim"/usr/share/lintian/*
  printf '%s\n' 'path-exclude /usr/share/doc/*' 'path-include /usr/share/doc/*/copyright' \
    'path-exclude /usr/share/man/*' 'path-exclude /usr/share/groff/*' \
    'path-exclude /usr/share/info/*' 'path-exclude /usr/share/lintian/*' \
    'path-exclude /usr/share/locale/*' 'path-include /usr/share/locale/locale.alias' \
    >"$slim/etc/dpkg/dpkg.cfg.d/docker-slim"
  tar -C "$slim" -c . | docker import - debian:12-slim >/dev/null
  rm -rf "$slim"
  docker image ls debian
}

# --- the images (classic builder, host network for apt-get)
build_target() {  # build_target TARGET: the image ghostball-TARGET:latest
  local target="$1" log="$logs/build-$1.log"
  # Every line stamped with the seconds since the start, for the per-step times below.
  local t0="$SECONDS" rc=0
  DOCKER_BUILDKIT=0 timeout 3600 "$docker_cli" build --network host -f docker/Dockerfile \
    --target "$target" --build-arg JOBS=2 -t "ghostball-$target:latest" . 2>&1 |
    while IFS= read -r line; do printf '%5d %s\n' "$((SECONDS - t0))" "$line"; done >"$log" || rc=$?
  if [ "$rc" -ne 0 ]; then
    tail -n 40 "$log" >&2
    return 1
  fi
  grep -E '^ *[0-9]+ Sending build context' "$log" | tail -n 1 | sed 's/^ *[0-9]* /  /'
  # Seconds per Dockerfile step ("Step 7/25 : RUN ..."), cached ones marked by the builder.
  awk 'function out() { if (name != "") printf "  %5ds %-8s %s\n", last - t, cached, name }
       /^ *[0-9]+ Step [0-9]+\/[0-9]+ :/ { last = $1; out(); t = $1; cached = ""
                                          name = substr($0, index($0, "Step")) }
       / Using cache$/ { cached = "(cached)" }
       { last = $1 }
       END { out() }' "$log" | cut -c1-130
  docker image ls "ghostball-$target:latest"
}

# What the images hold: the files the compose files rely on, and that the programs start.
check_images() {
  local c
  docker run --rm ghostball-agent:latest --help >/dev/null
  docker run --rm ghostball-server:latest --help >/dev/null
  # The health check's shell.
  docker run --rm --entrypoint /usr/bin/bash ghostball-server:latest -c 'exec 3<&-; echo "bash ok"'
  # The planner's parameter file, as committed.
  c="$(docker create ghostball-agent:latest)"
  docker cp "$c:/usr/local/share/ghostball/planner/default_params.json" - | tar -xO >"$logs/default_params.json"
  docker cp "$c:/usr/share/ghostball/packages" - | tar -xO >"$logs/agent-packages.txt"
  cmp "$logs/default_params.json" agent/planner/default_params.json
  echo "docker-smoke: agent image: planner parameters in /usr/local/share/ghostball/planner/;" \
    "libraries of: $(tr '\n' ' ' <"$logs/agent-packages.txt")"
  docker export "$c" | tar -tv >"$logs/agent-files.txt"
  docker rm "$c" >/dev/null
  c="$(docker create ghostball-server:latest)"
  docker cp "$c:/usr/share/ghostball/packages" - | tar -xO >"$logs/server-packages.txt"
  docker export "$c" | tar -tv >"$logs/server-files.txt"
  docker rm "$c" >/dev/null
  echo "docker-smoke: server image: libraries of: $(tr '\n' ' ' <"$logs/server-packages.txt")"
}

# --- the match
free_port() {  # a loopback TCP port nobody listens on, from a range outside the usual ones
  local p i
  for ((i = 0; i < 200; i++)); do
    p=$((20000 + RANDOM % 30000))
    if ! timeout 1 bash -c "exec 3<>/dev/tcp/127.0.0.1/$p" 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  return 1
}

server_id=""  # the server container: the same one before and after the restart
in_server() { timeout 60 "$docker_cli" exec "$server_id" /usr/local/bin/ghostball-server "$@"; }
# Games of match 1 finished so far, from the running server's database file: the last line of
# `results` reads "match 1: alice vs bob, 2/4 games, playing".
finished_games() {
  in_server results --db /data/ghostball.db 2>/dev/null |
    sed -n 's|^match 1: .*, \([0-9]*\)/[0-9]* games, .*|\1|p' | grep . || echo 0
}

wait_until() {  # wait_until SECONDS DESCRIPTION COMMAND...: polls COMMAND every second
  local limit="$1" what="$2" i
  shift 2
  for ((i = 0; i < limit; i++)); do
    "$@" && return 0
    sleep 1
  done
  echo "docker-smoke: timed out after ${limit}s waiting for $what" >&2
  return 1
}
healthy() { [ "$(docker inspect -f '{{.State.Health.Status}}' "$server_id")" = healthy ]; }
some_games_finished() { [ "$(finished_games)" -ge 1 ]; }
all_games_finished() { [ "$(finished_games)" -ge "$games" ]; }

start_match() {
  GHOSTBALL_PORT="$(free_port)"
  GHOSTBALL_HTTP_PORT="$(free_port)"
  [ "$GHOSTBALL_PORT" != "$GHOSTBALL_HTTP_PORT" ] || GHOSTBALL_HTTP_PORT="$(free_port)"
  export GHOSTBALL_PORT GHOSTBALL_HTTP_PORT GHOSTBALL_GAMES="$games"
  echo "docker-smoke: ports $GHOSTBALL_PORT (JSON protocol), $GHOSTBALL_HTTP_PORT (HTTP)"
  timeout 300 "$compose_cli" -f "$compose_file" -p "$project" up -d --no-build
  server_id="$(compose ps -q server)"
  wait_until 60 "the server's health check" healthy
}

kill_and_restart_server() {
  wait_until 900 "a first finished game" some_games_finished
  if [ "$(finished_games)" -ge "$games" ]; then
    echo "docker-smoke: all games finished before the server could be killed" >&2
    return 1
  fi
  local id="$server_id" before
  before="$(docker inspect -f '{{.State.StartedAt}}' "$id")"
  echo "docker-smoke: $(finished_games)/$games games finished; SIGKILL to the server container"
  docker kill --signal KILL "$id" >/dev/null
  wait_until 30 "the server container to stop" \
    bash -c "[ \"\$($docker_cli inspect -f '{{.State.Running}}' $id)\" = false ]"
  timeout 120 "$compose_cli" -f "$compose_file" -p "$project" start server
  wait_until 60 "the restarted server's health check" healthy
  [ "$(docker inspect -f '{{.State.StartedAt}}' "$id")" != "$before" ]
  echo "docker-smoke: server restarted on the same volume; its log since:"
  docker logs --since "$before" "$id" 2>&1 | grep -E 'resumed|recover' | sed 's/^/  /' || true
}

finish_match() {
  wait_until 900 "all $games games to finish" all_games_finished
  in_server results --db /data/ghostball.db | tee "$logs/results.txt"
  [ "$(finished_games)" -eq "$games" ]
  grep -qE "^match 1: alice vs bob, $games/$games games, finished" "$logs/results.txt"
  echo "docker-smoke: $games/$games games finished, the restart survived"
  local c
  for c in $(compose ps -q); do
    docker inspect -f '  {{.Name}}: {{.State.Status}}, exit {{.State.ExitCode}}, restarted by the engine {{.RestartCount}} times' "$c"
  done
}

export_game() {
  # Into the volume (as the image's user), then read back through the container.
  # Into the volume, as the image's user, then out of the container.
  in_server export-game --db /data/ghostball.db 1 -o /data/game1.json
  timeout 60 "$docker_cli" cp "$server_id:/data/game1.json" - | tar -xO >"$logs/game1.json"
  local shots
  shots="$(grep -c '"shot_id"' "$logs/game1.json" || true)"
  echo "docker-smoke: game 1 exported: $(wc -c <"$logs/game1.json") bytes, $shots shots ($logs/game1.json)"
  grep -q '"status": *"finished"' "$logs/game1.json"
  [ "$shots" -ge 1 ]
}

check_health() {
  local body
  body="$(curl -fsS --max-time 5 "http://127.0.0.1:$GHOSTBALL_HTTP_PORT/api/health")"
  echo "docker-smoke: GET /api/health from the host: $body"
  [ "$body" = '{"ok":true}' ]
}

report_images() {
  docker image ls --format '{{.Repository}}:{{.Tag}}  {{.Size}}' | grep -E '^(ghostball|debian)' | sort
  local t
  for t in server agent; do
    echo "docker-smoke: layers of ghostball-$t:latest"
    docker history --format '{{.Size}}\t{{.CreatedBy}}' "ghostball-$t:latest" | cut -c1-120 | sed 's/^/  /'
  done
}

# The Debian package of the build tree (cpack -G DEB, issue 17) on a fresh debian:12: apt installs
# it with its declared dependencies, then the binaries run, the Python package imports and plans,
# and `ghostball match` plays a game. Skipped without a configured build/release.
deb_package() {
  (cd build/release && rm -f ghostball_*.deb && cpack -G DEB >"$logs/cpack.log" 2>&1)
  local deb
  deb="$(basename "$(ls build/release/ghostball_*.deb)")"
  timeout 900 "$docker_cli" run --rm --network host -v "$repo/build/release:/deb:ro" debian:12 \
    bash -c "set -e; apt-get update -qq; apt-get install -y -qq /deb/$deb >/tmp/apt.log 2>&1 \
      || { tail -20 /tmp/apt.log; exit 1; }
      ghostball-server --help >/dev/null
      cd /tmp && python3 -c 'import ghostball; t = ghostball.TableState.rack(1); \
        print(\"import ghostball:\", ghostball.__file__, ghostball.simulate(t, (0, 0, 10, 270, 5)).pocketed, \
              ghostball.plan(ghostball.GameState.rack(\"nine\", 1))[1][\"kind\"])'
      ghostball match --games 1 --p1 greedy --p2 random --clock 60 | grep -E 'game 1/1: winner'" \
    | tee "$logs/deb.txt"
  echo "docker-smoke: $deb installed on a fresh debian:12 ($(wc -c <"build/release/$deb") bytes)"
}

stop_match() {
  save_container_logs
  timeout 120 "$compose_cli" -f "$compose_file" -p "$project" down -v --timeout 10
}

step "install packages" install_packages
mkdir -p "$cache" "$logs"
# One run at a time per cache (the data root belongs to one daemon).
exec 9>"$cache/lock"
flock -w 1800 9 || { echo "docker-smoke: $cache is locked by another run" >&2; exit 1; }
step "start dockerd" start_dockerd
step "base root file system (debootstrap)" make_rootfs
step "import debian:12 and debian:12-slim" import_base
# The build stage gets a tag of its own: its layers are the cache of the next run, and the
# final images (FROM scratch) do not reference them, so `image prune` would remove them.
step "build stage (apt-get, compile)" build_target build
step "build target server" build_target server
step "build target agent" build_target agent
step "check the images' files" check_images
step "compose config -q (both files)" bash -c "$compose_cli -f docker/compose.yaml config -q && $compose_cli -f docker/compose.host.yaml config -q"
step "start the match (compose up)" start_match
step "kill -9 the server mid-match, restart" kill_and_restart_server
step "finish the match ($games games)" finish_match
step "export a game" export_game
step "viewer /api/health from the host" check_health
step "image sizes" report_images
step "compose down" stop_match
if [ -f build/release/CMakeCache.txt ]; then
  step "the .deb on a fresh debian:12 (apt install, import, a match)" deb_package
fi
echo "docker-smoke: OK"
