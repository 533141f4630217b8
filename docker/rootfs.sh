#!/usr/bin/env bash
# Assembles a runtime image's whole file system in DEST, in the Dockerfile's build stage: the
# given programs and exactly the shared libraries `ldd` says they load (libc and the dynamic
# loader included), taken from the build stage's Debian packages, with those packages'
# copyright files and a list of them (name and version) in DEST/usr/share/ghostball/packages;
# /etc/passwd and /etc/group with the user ghostball (uid/gid 10001), /tmp, and nothing else.
# The final image is `FROM scratch` plus this tree: no package manager and no shell unless a
# shell is one of the programs (the server's health check uses bash's /dev/tcp).
#   rootfs.sh DEST PROGRAM...   (a PROGRAM under /build or /out is installed stripped into
#                                /usr/local/bin; one already on the system keeps its path)
set -euo pipefail
dest="$1"
shift
mkdir -p "$dest"/usr/bin "$dest"/usr/local/bin "$dest"/usr/lib/x86_64-linux-gnu "$dest"/usr/lib64 \
  "$dest"/etc "$dest"/tmp "$dest"/usr/share/ghostball
# Debian 12's merged /usr: the programs' ELF interpreter is /lib64/ld-linux-x86-64.so.2.
ln -sfn usr/bin "$dest/bin"
ln -sfn usr/lib "$dest/lib"
ln -sfn usr/lib64 "$dest/lib64"
chmod 1777 "$dest/tmp"

libs=()
for prog in "$@"; do
  case "$prog" in
    /build/* | /out/*) install -D -s -m 0755 "$prog" "$dest/usr/local/bin/$(basename "$prog")" ;;
    *) install -D -m 0755 "$prog" "$dest/usr/bin/$(basename "$prog")" ;;
  esac
  if ldd "$prog" | grep -q 'not found'; then
    ldd "$prog" >&2
    echo "rootfs.sh: $prog misses a library" >&2
    exit 1
  fi
  # "libfoo.so.1 => /lib/x86_64-linux-gnu/libfoo.so.1 (0x...)" and the loader's own line.
  while read -r lib; do libs+=("$lib"); done < <(ldd "$prog" | awk '
    $2 == "=>" && $3 ~ /^\// { print $3 }
    $1 ~ /^\// { print $1 }')
done

declare -A packages=()
for lib in $(printf '%s\n' "${libs[@]}" | sort -u); do
  name="$(basename "$lib")"
  # Under the name the loader asks for (the soname), the file's contents (not the symlink).
  cp -L "$lib" "$dest/usr/lib/x86_64-linux-gnu/$name"
  # Which package it comes from: bookworm's packages list /lib/... or /usr/lib/... paths, so
  # match the file name in any directory.
  pkg="$(dpkg -S "*/$(basename "$(readlink -f "$lib")")" | head -n 1 | cut -d: -f1)"
  packages["$pkg"]=1
done
ln -sfn ../lib/x86_64-linux-gnu/ld-linux-x86-64.so.2 "$dest/usr/lib64/ld-linux-x86-64.so.2"

for pkg in $(printf '%s\n' "${!packages[@]}" | sort); do
  dpkg-query -W -f='${Package} ${Version}\n' "$pkg" >>"$dest/usr/share/ghostball/packages"
  if [ -f "/usr/share/doc/$pkg/copyright" ]; then
    install -D -m 0644 "/usr/share/doc/$pkg/copyright" "$dest/usr/share/doc/$pkg/copyright"
  fi
done
# The loader's cache (/etc/ld.so.cache), as on Debian, for the one library directory.
echo /usr/lib/x86_64-linux-gnu >"$dest/etc/ld.so.conf"
ldconfig -r "$dest"

printf '%s\n' 'root:x:0:0:root:/root:/usr/sbin/nologin' \
  'ghostball:x:10001:10001:ghostball:/data:/usr/sbin/nologin' >"$dest/etc/passwd"
printf '%s\n' 'root:x:0:' 'ghostball:x:10001:' >"$dest/etc/group"
# Name lookups: the engine's /etc/hosts first, then its DNS (the compose service names).
printf '%s\n' 'passwd: files' 'group: files' 'hosts: files dns' >"$dest/etc/nsswitch.conf"
echo "rootfs.sh: $dest: $* and ${#packages[@]} packages' libraries:" \
  "$(tr '\n' ' ' <"$dest/usr/share/ghostball/packages")"
