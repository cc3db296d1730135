#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Network numbers for docs/benchmarks-network.md (all on 127.0.0.1, bounded, self-stopping).

1. Bytes and requests for the first picture (header + index + channel 0) and for the whole
   stream, for the sample DEM and MRI streams, as nginx's access log counts them.
2. Time to the first picture and to the whole stream over a 1 MB/s nginx limit_rate link
   (`splinewave decompress URL --channels 1 --json`, the "read" timing).
3. Load: C concurrent clients x N opens each (an open = the client's two requests: the first
   64 KiB, then the rest by Range), against `splinewave serve` and against nginx; every body is
   checked byte for byte against the file; requests/s, MB/s, p50 / p99 open latency.

Usage: scripts/bench_network.py [--build build] [--clients 50] [--opens 20] [--mri-stream PATH]
       [--out docs/benchmarks-network.md]
The MRI stream is compressed from sample_data (--keep 0.05, ~40 s) unless --mri-stream is given.
"""
import argparse, datetime, hashlib, http.client, json, os, re, shutil, socket, statistics
import subprocess, sys, tempfile, threading, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit("bench_network: %s failed: %s" % (" ".join(cmd), p.stderr.strip()))
    return p.stdout


def access_lines(log, start):
    with open(log) as f:
        f.seek(start)
        return [l.split() for l in f.read().splitlines() if l.strip()]


def wait_lines(log, start, n):
    for _ in range(200):
        lines = access_lines(log, start)
        if len(lines) >= n:
            return lines
        time.sleep(0.01)
    return access_lines(log, start)


class Link:
    """A 1 MB/s link without burst (unlike nginx limit_rate, which sends the first second's worth
    at once): a TCP relay on 127.0.0.1 whose downstream bytes, over all connections, pass a
    shared pacing clock."""

    def __init__(self, upstream_port, rate):
        self.upstream, self.rate, self.lock, self.next = upstream_port, rate, threading.Lock(), 0.0
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(64)
        self.port = self.sock.getsockname()[1]
        self.stop = False
        threading.Thread(target=self.accept, daemon=True).start()

    def pace(self, n):
        with self.lock:
            now = time.perf_counter()
            self.next = max(self.next, now) + n / self.rate
            wait = self.next - now
        time.sleep(wait)

    def accept(self):
        while not self.stop:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            threading.Thread(target=self.relay, args=(c,), daemon=True).start()

    def relay(self, c):
        u = socket.create_connection(("127.0.0.1", self.upstream), timeout=60)
        c.settimeout(60)
        def up():
            try:
                while (d := c.recv(65536)):
                    u.sendall(d)
            except OSError:
                pass
        threading.Thread(target=up, daemon=True).start()
        try:
            while (d := u.recv(4096)):
                self.pace(len(d))
                c.sendall(d)
        except OSError:
            pass
        c.close()
        u.close()

    def close(self):
        self.stop = True
        self.sock.close()


def first_bytes_ms(port, path, needed):
    """Time until the first `needed` bytes of the stream arrived (the client's first request)."""
    t0 = time.perf_counter()
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    c.request("GET", path, headers={"Range": "bytes=0-65535"})
    r = c.getresponse()
    got = 0
    while got < needed:
        d = r.read1(65536)
        if not d:
            break
        got += len(d)
    dt = (time.perf_counter() - t0) * 1000
    c.close()
    return dt


def open_stream(host, port, path, expected, stats):
    """The client's access pattern: bytes 0-65535, then the rest; checks the bytes."""
    t0 = time.perf_counter()
    c = http.client.HTTPConnection(host, port, timeout=60)
    c.request("GET", path, headers={"Range": "bytes=0-65535"})
    r = c.getresponse()
    body = r.read()
    assert r.status in (200, 206), r.status
    requests = 1
    total = len(body)
    cr = r.getheader("Content-Range")
    if r.status == 206 and cr:
        total = int(cr.split("/")[1])
    if len(body) < total:
        c.request("GET", path, headers={"Range": "bytes=%d-%d" % (len(body), total - 1), "If-Range": r.getheader("ETag") or ""})
        r2 = c.getresponse()
        rest = r2.read()
        assert r2.status == 206, r2.status
        body += rest
        requests += 2 - 1
    c.close()
    ok = hashlib.sha256(body).hexdigest() == expected
    dt = time.perf_counter() - t0
    with stats["lock"]:
        stats["lat"].append(dt)
        stats["bytes"] += len(body)
        stats["requests"] += requests
        stats["bad"] += 0 if ok else 1


def load(host, port, path, expected, clients, opens):
    stats = {"lock": threading.Lock(), "lat": [], "bytes": 0, "requests": 0, "bad": 0}
    def worker():
        for _ in range(opens):
            open_stream(host, port, path, expected, stats)
    threads = [threading.Thread(target=worker) for _ in range(clients)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    lat = sorted(stats["lat"])
    p = lambda q: lat[min(len(lat) - 1, int(q * len(lat)))] * 1000
    return {"opens": len(lat), "requests": stats["requests"], "bad": stats["bad"], "wall_s": wall,
            "req_per_s": stats["requests"] / wall, "mb_per_s": stats["bytes"] / wall / 1e6, "p50_ms": p(0.5), "p99_ms": p(0.99)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--opens", type=int, default=20)
    ap.add_argument("--mri-stream")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmarks-network.md"))
    a = ap.parse_args()
    binary = os.path.join(a.build, "bin", "splinewave")
    work = tempfile.mkdtemp(prefix="splinewave-bench-net-")
    os.chmod(work, 0o755)  # nginx workers run as another user when started by root
    data = os.path.join(work, "data")
    os.makedirs(data)
    print("bench_network: work folder", work, flush=True)
    run([binary, "compress", os.path.join(ROOT, "sample_data/terrain/jacksboro_fault_dem.tif"), "-o", os.path.join(data, "dem.swv"), "--bpp", "2"])
    if a.mri_stream:
        shutil.copy(a.mri_stream, os.path.join(data, "mri.swv"))
    else:
        print("bench_network: compressing the MRI (--keep 0.05, ~40 s)", flush=True)
        run([binary, "compress", os.path.join(ROOT, "sample_data/volume/colin27_t1_1mm.nii.gz"), "-o", os.path.join(data, "mri.swv"), "--keep", "0.05"])
    fixture = os.path.join(ROOT, "tests/net/nginx_fixture.sh")
    server = os.path.join(work, "nginx")
    run(["bash", fixture, "start", server, data])
    serve = None
    try:
        port = int(open(os.path.join(server, "port")).read())
        log = os.path.join(server, "access.log")
        serve = subprocess.Popen([binary, "serve", data, "--port", "0", "--exit-after", "3600"], stdout=subprocess.PIPE, text=True)
        sport = int(re.search(r":(\d+)/", serve.stdout.readline()).group(1))
        link = Link(port, 1e6)
        rows = []
        for name in ("dem.swv", "mri.swv"):
            info = json.loads(run([binary, "info", os.path.join(data, name), "--json"]))
            size = os.path.getsize(os.path.join(data, name))
            first_needed = info["channels"][0]["offset"] + info["channels"][0]["length"]
            row = {"name": name, "size": size, "channels": len(info["channels"]), "header": info["header_bytes"], "first_needed": first_needed}
            for label, k in (("first", ["--channels", "1"]), ("whole", [])):
                start = os.path.getsize(log)
                j = json.loads(run([binary, "decompress", "http://127.0.0.1:%d/%s" % (port, name), "-o", os.path.join(work, "out.raw"), "--json"] + k))
                lines = wait_lines(log, start, 1)
                time.sleep(0.2)
                lines = access_lines(log, start)
                row[label + "_requests"] = len(lines)
                row[label + "_bytes"] = sum(int(l[2]) for l in lines)
                j = json.loads(run([binary, "decompress", "http://127.0.0.1:%d/%s" % (link.port, name), "-o", os.path.join(work, "out.raw"), "--json"] + k))
                row[label + "_ms_1mbps"] = j["timings_ms"]["read"]
                j = json.loads(run([binary, "decompress", "http://127.0.0.1:%d/mbps/%s" % (port, name), "-o", os.path.join(work, "out.raw"), "--json"] + k))
                row[label + "_ms_limit_rate"] = j["timings_ms"]["read"]
            row["first_arrival_ms_1mbps"] = first_bytes_ms(link.port, "/" + name, first_needed)
            rows.append(row)
            print("bench_network:", row, flush=True)
        loads = []
        for name in ("dem.swv", "mri.swv"):
            expected = hashlib.sha256(open(os.path.join(data, name), "rb").read()).hexdigest()
            for label, p in (("splinewave serve", sport), ("nginx", port)):
                r = load("127.0.0.1", p, "/" + name, expected, a.clients, a.opens)
                r.update({"stream": name, "server": label})
                loads.append(r)
                print("bench_network:", r, flush=True)
        link.close()
    finally:
        if serve:
            serve.terminate()
            serve.wait()
        run(["bash", fixture, "stop", server])
    commit = run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]).strip()
    cmd = "scripts/bench_network.py --clients %d --opens %d%s" % (a.clients, a.opens, " --mri-stream PATH" if a.mri_stream else "")
    out = []
    out.append("# Network benchmarks\n")
    out.append("Generated by `%s` on %s UTC, commit %s, %s (%d cores), nginx-light 1.22, libcurl 7.88, "
               "libmicrohttpd 0.9.75. Everything runs on 127.0.0.1; docs/remote.md explains the setup.\n"
               % (cmd, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), commit, socket.gethostname(), os.cpu_count()))
    out.append("## First picture vs whole stream (nginx access log)\n")
    out.append("DEM: sample_data/terrain/jacksboro_fault_dem.tif at `--bpp 2`; MRI: sample_data/volume/colin27_t1_1mm.nii.gz at "
               "`--keep 0.05`. First picture = header + index + channel 0 (`decompress URL --channels 1`); the client's first "
               "request asks for 64 KiB, so a stream shorter than that comes whole in one request. Times are over a 1 MB/s "
               "link (a pacing relay in front of nginx, shared by all connections, no burst — nginx's own `limit_rate 1m` "
               "sends the first megabyte at once): \"bytes arrived\" is when the first picture's bytes are in, the "
               "others are the client's whole read time (`decompress URL [--channels 1] --json`, timing \"read\", which "
               "for the first picture includes the rest of the 64 KiB first request). The last two columns are the same "
               "reads over nginx's own `limit_rate 1m`, for comparison.\n")
    out.append("| stream | bytes | channels | header + index | needed for the first picture | first picture: requests / bytes sent | first picture's bytes arrived | first picture read | whole: requests / bytes sent | whole read | limit_rate 1m: first picture | limit_rate 1m: whole |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        out.append("| %s | %d | %d | %d | %d | %d / %d | %.0f ms | %.0f ms | %d / %d | %.0f ms | %.0f ms | %.0f ms |" % (
            r["name"], r["size"], r["channels"], r["header"], r["first_needed"], r["first_requests"], r["first_bytes"],
            r["first_arrival_ms_1mbps"], r["first_ms_1mbps"], r["whole_requests"], r["whole_bytes"], r["whole_ms_1mbps"],
            r["first_ms_limit_rate"], r["whole_ms_limit_rate"]))
    out.append("\n## Load: %d concurrent clients x %d opens each\n" % (a.clients, a.opens))
    out.append("An open is the client's access pattern (bytes 0-65535, then the rest by one Range request). The load "
               "generator is Python threads on the same 2-core machine as the server, so these are lower bounds of "
               "what either server can do; every body was compared with the file (\"bad\" = mismatches).\n")
    out.append("| stream | server | opens | requests | bad | requests/s | MB/s | p50 open | p99 open |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    for r in loads:
        out.append("| %s | %s | %d | %d | %d | %.0f | %.1f | %.1f ms | %.1f ms |" % (
            r["stream"], r["server"], r["opens"], r["requests"], r["bad"], r["req_per_s"], r["mb_per_s"], r["p50_ms"], r["p99_ms"]))
    open(a.out, "w").write("\n".join(out) + "\n")
    print("bench_network: wrote", a.out)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
