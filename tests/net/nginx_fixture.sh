#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# CTest fixture: a real nginx on 127.0.0.1 serving DATA_DIR, unprivileged, in the foreground of
# a background job (`nginx -p TMP -c CONF -g 'daemon off;'`). Locations:
#   /       plain static files (gzip off, ETag on, CORS headers as docs/remote.md recommends)
#   /slow/  the same files at limit_rate 256k per connection (a slow link)
#   /mbps/  the same files at limit_rate 1m per connection (docs/remote.md's 1 MB/s link)
#   /norange/ max_ranges 0: Range is ignored, every answer is 200 with the whole file
# Access log: "$request_uri $status $body_bytes_sent \"$http_range\"" per request.
# Usage: nginx_fixture.sh start WORK_DIR DATA_DIR   (writes WORK_DIR/port, WORK_DIR/nginx.pid)
#        nginx_fixture.sh stop WORK_DIR
set -euo pipefail
cmd=$1 work=$2
case "$cmd" in
start)
  data=$3
  nginx_bin=$(command -v nginx || echo /usr/sbin/nginx)
  [[ -x "$nginx_bin" ]] || { echo "nginx_fixture: nginx not installed (scripts/install_deps.sh installs nginx-light)" >&2; exit 1; }
  if [[ -f "$work/nginx.pid" ]]; then kill "$(cat "$work/nginx.pid")" 2>/dev/null || true; fi
  rm -rf "$work"
  mkdir -p "$work/tmp" "$data"
  # Started by root, nginx runs its workers as nobody, who may not traverse the build tree's
  # parents (a home folder): keep them as the invoking user.
  user_line=""
  if [[ $(id -u) -eq 0 ]]; then user_line="user root;"; fi
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  cat > "$work/nginx.conf" <<CONF
$user_line
worker_processes 1;
pid $work/nginx.pid;
error_log $work/error.log warn;
events { worker_connections 512; }
http {
  types { application/octet-stream swv; application/json json; }
  default_type application/octet-stream;
  log_format bytes '\$request_uri \$status \$body_bytes_sent "\$http_range"';
  access_log $work/access.log bytes;
  client_body_temp_path $work/tmp/body;
  proxy_temp_path $work/tmp/proxy;
  fastcgi_temp_path $work/tmp/fastcgi;
  uwsgi_temp_path $work/tmp/uwsgi;
  scgi_temp_path $work/tmp/scgi;
  sendfile on;
  gzip off;
  etag on;
  server {
    listen 127.0.0.1:$port;
    root $data;
    location / {
      add_header Access-Control-Allow-Origin "*" always;
      add_header Access-Control-Allow-Headers "Range, If-Range" always;
      add_header Access-Control-Expose-Headers "Content-Range, Content-Length, ETag" always;
    }
    location /slow/ { alias $data/; limit_rate 256k; }
    location /mbps/ { alias $data/; limit_rate 1m; }
    location /norange/ { alias $data/; max_ranges 0; }
  }
}
CONF
  "$nginx_bin" -e "$work/error.log" -p "$work" -c "$work/nginx.conf" -g 'daemon off;' </dev/null >"$work/stdout.log" 2>&1 &
  echo $! > "$work/nginx.pid.job"
  for _ in $(seq 1 100); do
    if python3 -c "import socket,sys; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null; then
      echo "$port" > "$work/port"
      echo "nginx_fixture: nginx on 127.0.0.1:$port serving $data"
      exit 0
    fi
    sleep 0.1
  done
  echo "nginx_fixture: nginx did not start:" >&2; cat "$work/error.log" >&2 || true
  exit 1
  ;;
stop)
  for f in "$work/nginx.pid" "$work/nginx.pid.job"; do
    if [[ -f "$f" ]]; then kill "$(cat "$f")" 2>/dev/null || true; fi
  done
  exit 0
  ;;
esac
echo "usage: nginx_fixture.sh start WORK DATA | stop WORK" >&2
exit 2
