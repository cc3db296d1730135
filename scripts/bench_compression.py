#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Compression benchmark of the splinewave CLI against lossless and lossy peers; prints
markdown tables (docs/benchmarks-compression.md holds a run of it).

  (1) Paper Table 1 on the MRI: the paper's coder (§3.2) against gzip -9, bzip2 -9, zstd -19 and
      xz -9 on the same quantised coefficient vector (--dump-quantized, int32 LE), 8 / 16 bits,
      50 % / 10 % of the coefficients.
  (2) Rate-distortion on the DEM and the MRI at 0.25 / 0.5 / 1 / 2 bits per value: splinewave
      (paper coder with greedy and magnitude oracles, context coder at orders 4 and 2, --bpp) against zfp (fixed rate) and OpenJPEG (DEM only),
      every decoder's output scored here: PSNR = 20 log10((max - min) / RMSE) over the samples.
  (3) The paper's settings (DEM --keep 0.05 --levels 7 --bits 10, MRI --keep 0.2 --levels 4
      --bits 20): ratio and PSNR.
  (4) Speed on one core (taskset -c 0): MB/s of float32-equivalent input (4 bytes x samples).
  (5) Transform bound: N-term PSNR of our coefficients without quantisation against CDF 9/7
      (pywt, python3-pywt) at the counts (2) kept.

  (6) Default settings against SPERR (--sperr2d / --sperr3d; said when absent) and OpenJPEG (2-D)
      in the same run: each peer at 0.25 / 0.5 / 1 / 2 bits per value, then ours with --psnr at the
      peer's PSNR (default, and each --coder), as ratios of bytes (--only anchors runs just this).

Usage: scripts/bench_compression.py [--binary build-cli/bin/splinewave] [--data sample_data]
       [--work DIR] [--dem-only] [--only SECTION] [--sperr2d PATH] [--sperr3d PATH]
Needs numpy (python3-numpy), pywt (python3-pywt, for (5)), gzip, bzip2, zstd, xz, zfp, opj_compress/opj_decompress
(scripts/install_deps.sh --with-peers). Takes ~30-45 minutes on 2 shared cores (the MRI rate searches dominate).
"""
import os
import sys

from debian_python import require

np = require("numpy", "python3-numpy")

import argparse
import json
import math
import shutil
import subprocess
import tempfile
import time

RATES = [0.25, 0.5, 1.0, 2.0]
# Reference numbers quoted in the issue (PSNR dB at RATES).
REFERENCE = {
    "dem": [("SPERR (reference)", [37.5, 41.7, 46.2, 52.2]),
            ("OpenJPEG (reference)", [37.4, 41.8, 46.5, 52.9]),
            ("zfp (reference)", [None, None, 21.0, 37.1])],
    "mri": [("SPERR (reference)", [39.4, 43.3, 48.4, 56.6]),
            ("zfp (reference)", [23.1, 29.4, 35.5, 41.7])],
}
TYPES = {"uint8": np.uint8, "int8": np.int8, "uint16": np.uint16, "int16": np.int16,
         "uint32": np.uint32, "int32": np.int32, "float32": np.float32, "float64": np.float64}


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def run(cmd, stdout=None, one_core=False):
    """Runs cmd (list); returns (stdout bytes, wall seconds). Raises with stderr on failure."""
    if one_core and shutil.which("taskset"):
        cmd = ["taskset", "-c", "0"] + cmd
    t = time.perf_counter()
    p = subprocess.run(cmd, stdout=stdout if stdout is not None else subprocess.PIPE, stderr=subprocess.PIPE)
    dt = time.perf_counter() - t
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr.decode(errors="replace")))
    return p.stdout, dt


def read_raw(path_raw):
    """numpy array (float64, C order = reversed dims) of a raw + JSON sidecar grid."""
    meta = json.load(open(os.path.splitext(path_raw)[0] + ".json"))
    a = np.fromfile(path_raw, dtype=np.dtype(TYPES[meta["type"]]).newbyteorder("<"))
    return a.astype(np.float64).reshape(list(reversed(meta["dims"]))), meta


def psnr(orig, dec):
    rng = float(orig.max() - orig.min())
    rmse = float(np.sqrt(np.mean((dec.astype(np.float64) - orig) ** 2)))
    return (20 * math.log10(rng / rmse) if rmse > 0 else float("inf")), rmse


def fmt(x, digits=1):
    if x is None:
        return "—"
    if isinstance(x, float) and math.isinf(x):
        return "∞"
    return "%.*f" % (digits, x)


class Bench:
    def __init__(self, args):
        self.bin = os.path.abspath(args.binary)
        self.data = os.path.abspath(args.data)
        self.work = args.work or tempfile.mkdtemp(prefix="splinewave_bench_")
        os.makedirs(self.work, exist_ok=True)
        self.dem_only = args.dem_only
        self.inputs = {"dem": os.path.join(self.data, "terrain", "jacksboro_fault_dem.tif"),
                       "mri": os.path.join(self.data, "volume", "colin27_t1_1mm.nii.gz")}
        self.orig = {}
        self.dims = {}
        self.notes = []
        for name in (["dem"] if self.dem_only else ["dem", "mri"]):
            raw = self.path(name + "_orig.raw")
            run([self.bin, "convert", self.inputs[name], "-o", raw, "-q"])
            self.orig[name], meta = read_raw(raw)
            self.dims[name] = meta["dims"]

    def path(self, name):
        return os.path.join(self.work, name)

    def samples(self, name):
        return int(self.orig[name].size)

    def compress(self, name, tag, args, one_core=False):
        out = self.path("%s_%s.swv" % (name, tag))
        stdout, wall = run([self.bin, "compress", self.inputs[name], "-o", out, "--json"] + args, one_core=one_core)
        j = json.loads(stdout)
        j["wall_s"] = wall
        j["file"] = out
        return j

    def decompress_score(self, name, swv, one_core=False):
        raw = os.path.splitext(swv)[0] + "_dec.raw"
        stdout, _ = run([self.bin, "decompress", swv, "-o", raw, "--json"], one_core=one_core)
        dec, _ = read_raw(raw)
        p, rmse = psnr(self.orig[name], dec)
        return p, rmse, json.loads(stdout)

    # (1) ------------------------------------------------------------------------------------
    def table1(self):
        log("table 1: MRI lossless stage")
        oracle = "magnitude"
        coders = [("gzip -9", ["gzip", "-9", "-c"]), ("bzip2 -9", ["bzip2", "-9", "-c"]),
                  ("zstd -19", ["zstd", "-19", "-q", "-c"]), ("xz -9", ["xz", "-9", "-c"])]
        cells = [(8, 0.5), (8, 0.1), (16, 0.5), (16, 0.1)]
        ctx = "encode (context coder, ours)"
        sizes = {"encode (paper §3.2, ours)": [], ctx: [], "whole .swv stream": []}
        times = {"encode (paper §3.2, ours)": 0.0, ctx: 0.0}
        for label, _ in coders:
            sizes[label] = []
            times[label] = 0.0
        raw_sizes = []
        for bits, keep in cells:
            tag = "t1_%d_%d" % (bits, int(keep * 100))
            dump = self.path(tag + ".i32")
            j = self.compress("mri", tag, ["--keep", str(keep), "--bits", str(bits), "--oracle", oracle,
                                           "--dump-quantized", dump])
            payload = sum(c["bytes"] for c in j["channels"]) + 40  # + the 40-byte Huffman table
            sizes["encode (paper §3.2, ours)"].append(payload / 1024)
            sizes["whole .swv stream"].append(j["compressed_bytes"] / 1024)
            times["encode (paper §3.2, ours)"] += j["timings_ms"]["encode"] / 1000
            raw_sizes.append(os.path.getsize(dump) / 1024)
            # The same quantised integers through the context-modelling arithmetic coder (no table).
            jc = self.compress("mri", tag + "_ctx", ["--keep", str(keep), "--bits", str(bits), "--oracle", oracle,
                                                      "--coder", "context"])
            sizes[ctx].append(sum(c["bytes"] for c in jc["channels"]) / 1024)
            times[ctx] += jc["timings_ms"]["encode"] / 1000
            for label, cmd in coders:
                with open(self.path(tag + ".cmp"), "wb") as f:
                    _, dt = run(cmd + [dump], stdout=f)
                sizes[label].append(os.path.getsize(self.path(tag + ".cmp")) / 1024)
                times[label] += dt
        lines = ["| coder | 8 bit, 50 % (KB) | 8 bit, 10 % (KB) | 16 bit, 50 % (KB) | 16 bit, 10 % (KB) | CPU, 4 runs (s) |",
                 "|---|---:|---:|---:|---:|---:|"]
        for label in ["encode (paper §3.2, ours)", ctx] + [c[0] for c in coders] + ["whole .swv stream"]:
            t = fmt(times[label], 2) if label in times else "(incl. header)"
            lines.append("| %s | %s | %s |" % (label, " | ".join("%.0f" % s for s in sizes[label]), t))
        lines.append("| uncompressed int32 vector | %s | 0 |" % " | ".join("%.0f" % s for s in raw_sizes))
        n = self.samples("mri")
        return ("### (1) Paper Table 1 on the MRI (181×217×181, %d coefficients; %s oracle)\n\n" % (
            int(raw_sizes[0] * 1024 / 4), oracle) + "\n".join(lines) + "\n\nSame integers for every coder: the "
            "quantised Fig. 7 vector from `--dump-quantized` (little-endian int32). Our time is the `encode` stage "
            "(histogram, Huffman table, channel coding); peers are timed as processes on the dump file. %d samples.\n" % n)

    # (2) ------------------------------------------------------------------------------------
    def zfp(self, name, rate):
        orig = self.orig[name]
        f32 = self.path(name + ".f32")
        if not os.path.exists(f32):
            orig.astype(np.float32).tofile(f32)
        dims = self.dims[name]
        dimarg = ["-%d" % len(dims)] + [str(d) for d in dims]
        z = self.path("%s_%g.zfp" % (name, rate))
        out = self.path("%s_%g_zfp.f32" % (name, rate))
        try:
            run(["zfp", "-f"] + dimarg + ["-r", str(rate), "-i", f32, "-z", z])
            run(["zfp", "-f"] + dimarg + ["-r", str(rate), "-z", z, "-o", out])
        except RuntimeError as e:
            log("zfp at %g: %s" % (rate, e))
            return None, None
        dec = np.fromfile(out, dtype="<f4").astype(np.float64).reshape(orig.shape)
        return psnr(orig, dec)[0], os.path.getsize(z) * 8 / orig.size

    def openjpeg(self, name, rate):
        """Irreversible 9/7 (-I) on a 16-bit PGM; the ratio is calibrated until the .j2k file
        is within 2 % below the rate (OpenJPEG counts the ratio against the PGM's precision)."""
        orig = self.orig[name]
        assert orig.ndim == 2
        pgm = self.path(name + ".pgm")
        maxval = int(orig.max())
        if not os.path.exists(pgm):
            with open(pgm, "wb") as f:
                f.write(b"P5\n%d %d\n%d\n" % (orig.shape[1], orig.shape[0], maxval))
                f.write(orig.astype(">u2").tobytes())
        prec = max(8, maxval.bit_length())
        ratio = prec / rate
        j2k = self.path("%s_%g.j2k" % (name, rate))
        bpp = None
        for _ in range(6):
            run(["opj_compress", "-i", pgm, "-o", j2k, "-I", "-r", "%.4f" % ratio])
            bpp = os.path.getsize(j2k) * 8 / orig.size
            if 0.98 * rate <= bpp <= rate:
                break
            ratio *= bpp / (0.99 * rate)
        dec_pgm = self.path("%s_%g_opj.pgm" % (name, rate))
        run(["opj_decompress", "-i", j2k, "-o", dec_pgm])
        data = open(dec_pgm, "rb").read()
        # P5 header: magic, width, height, maxval (with # comments), one whitespace.
        fields, pos = [], 0
        while len(fields) < 4:
            while data[pos:pos + 1].isspace() or data[pos:pos + 1] == b"#":
                if data[pos:pos + 1] == b"#":  # comment to the end of the line
                    pos = data.index(b"\n", pos)
                pos += 1
            start = pos
            while not data[pos:pos + 1].isspace():
                pos += 1
            fields.append(data[start:pos])
        pos += 1
        dtype = ">u2" if int(fields[3]) > 255 else "u1"
        dec = np.frombuffer(data, dtype=dtype, offset=pos).astype(np.float64).reshape(orig.shape)
        return psnr(orig, dec)[0], bpp

    # Rows of (2): label, extra compress arguments.
    RD_ROWS = [("paper coder, greedy oracle", ["--coder", "paper", "--oracle", "greedy"]),
               ("paper coder, magnitude oracle", ["--coder", "paper", "--oracle", "magnitude"]),
               ("`--coder context`, greedy oracle", ["--coder", "context", "--oracle", "greedy"]),
               ("`--coder context --order 2`, greedy oracle", ["--coder", "context", "--oracle", "greedy", "--order", "2"])]

    def rate_distortion(self, name):
        log("rate-distortion: " + name)
        rows = []
        kept = {}  # (row index, rate) -> (kept coefficients, levels, order)
        for r, (label, extra) in enumerate(self.RD_ROWS):
            cells = []
            for rate in RATES:
                tag = "rd_%d_%g" % (r, rate)
                t0 = time.perf_counter()
                j = self.compress(name, tag, ["--bpp", str(rate)] + extra)
                p, _, _ = self.decompress_score(name, j["file"])
                log("  %s [%s] %g bpv: %.2f dB at %.3f bpv, %d bits, %d levels, %.0f s" % (
                    name, label, rate, p, j["bits_per_value"], j["quant_bits"], j["levels"], time.perf_counter() - t0))
                if abs(p - j["psnr_db"]) > 0.05 and j["psnr_db"] is not None and math.isfinite(p):
                    self.notes.append("%s [%s] %g bpv: script PSNR %.2f dB vs compressor's %.2f dB (decoded values "
                                      "rounded to the source type)" % (name, label, rate, p, j["psnr_db"]))
                cells.append("%s (%.3f, %d b, M %d)" % (fmt(p, 1), j["bits_per_value"], j["quant_bits"], j["levels"]))
                kept[(r, rate)] = (j["kept_coefficients"], j["levels"], "2" if "--order" in extra else "4")
            rows.append(("splinewave, " + label, cells))
        cells = []
        for rate in RATES:
            p, bpp = self.zfp(name, rate)
            if p is None:
                cells.append("—")
            elif bpp > 1.05 * rate:  # zfp's fixed-rate mode has a minimum rate per block
                cells.append("— (rate not reachable: %s dB at %.3f)" % (fmt(p, 1), bpp))
            else:
                cells.append("%s (%.3f)" % (fmt(p, 1), bpp))
        rows.append(("zfp -r RATE (float32 input, ours)", cells))
        if self.orig[name].ndim == 2:
            cells = []
            for rate in RATES:
                p, bpp = self.openjpeg(name, rate)
                cells.append("%s (%.3f)" % (fmt(p, 1), bpp))
            rows.append(("OpenJPEG -I (16-bit PGM, ours)", cells))
        for label, values in REFERENCE[name]:
            rows.append((label, [fmt(v, 1) for v in values]))
        header = "| method | " + " | ".join("%g bpv" % r for r in RATES) + " |\n|---|" + "---:|" * len(RATES)
        body = "\n".join("| %s | %s |" % (label, " | ".join(cells)) for label, cells in rows)
        shape = "×".join(str(d) for d in self.dims[name])
        text = "### (2) Rate–distortion, %s (%s)\n\nPSNR in dB (actual bits per value; splinewave: the quantisation " \
               "bits and levels the `--bpp` search chose).\n\n%s\n%s\n" % (name.upper(), shape, header, body)
        return text, kept

    # (5) ------------------------------------------------------------------------------------
    def transform_bound(self, name, kept):
        """N-term approximation without quantisation: the PSNR of keeping the N coefficients the
        context/greedy rows kept, at 31 bits (quantisation noise ~2^-30 of the range), against the
        CDF 9/7 wavelet (SPERR's and JPEG 2000's lossy transform; pywt bior4.4, symmetric
        extension) keeping its N largest coefficients. An upper bound for any coder of our
        coefficients at that count."""
        log("transform bound: " + name)
        try:
            import pywt
        except ImportError:
            pywt = None
            self.notes.append("(5) CDF 9/7 column skipped: python3-pywt missing (scripts/install_deps.sh --with-peers)")
        rows = ["| rate (context, greedy) | N kept | B-spline k = 4, greedy (dB) | B-spline k = 2, greedy, same N (dB) | "
                "CDF 9/7, N largest (dB) | k = 4 vs CDF 9/7 |", "|---:|---:|---:|---:|---:|---:|"]
        a = self.orig[name].astype(np.float64)
        rng = float(a.max() - a.min())
        for rate in RATES:
            n, levels, _ = kept[(2, rate)]
            vals = []
            for order in ("4", "2"):
                lv = levels if order == "4" else kept[(3, rate)][1]
                j = self.compress(name, "nterm_%s_%g" % (order, rate),
                                  ["--count", str(n), "--bits", "31", "--oracle", "greedy", "--order", order, "--levels", str(lv)])
                p, _, _ = self.decompress_score(name, j["file"])
                vals.append(p)
            cdf = None
            if pywt is not None:
                lev = min(5, pywt.dwtn_max_level(a.shape, "bior4.4"))
                c = pywt.wavedecn(a, "bior4.4", mode="symmetric", level=lev)
                arr, sl = pywt.coeffs_to_array(c)
                t = np.partition(np.abs(arr).ravel(), arr.size - n)[arr.size - n]
                rec = pywt.waverecn(pywt.array_to_coeffs(np.where(np.abs(arr) >= t, arr, 0), sl, output_format="wavedecn"),
                                    "bior4.4", mode="symmetric")[tuple(slice(0, d) for d in a.shape)]
                cdf = 20 * math.log10(rng / math.sqrt(float(np.mean((rec - a) ** 2))))
            rows.append("| %g | %d | %.2f | %.2f | %s | %s |" % (rate, n, vals[0], vals[1], fmt(cdf, 2),
                                                                  "—" if cdf is None else "%+.2f dB" % (vals[0] - cdf)))
        shape = "×".join(str(d) for d in self.dims[name])
        return "### (5) Transform bound, %s (%s)\n\n%s\n\n%s\n" % (name.upper(), shape,
                                                                     " ".join(self.transform_bound.__doc__.split()),
                                                                     "\n".join(rows))

    # (3) + (4) --------------------------------------------------------------------------------
    def paper_settings(self):
        log("paper settings + speed")
        paper_runs = [("dem", ["--keep", "0.05", "--levels", "7", "--bits", "10", "--oracle", "greedy"], "1:40"),
                      ("mri", ["--keep", "0.2", "--levels", "4", "--bits", "20", "--oracle", "greedy"], "1:15")]
        default_runs = [(name, coder) for name in ("dem", "mri") for coder in (["--coder", "paper"], ["--coder", "context"])]
        if self.dem_only:
            paper_runs = paper_runs[:1]
            default_runs = default_runs[:2]
        lines = ["| data | settings | bytes | ratio (source type) | ratio (float32) | ratio (float64) | PSNR (dB) | paper ratio |",
                 "|---|---|---:|---:|---:|---:|---:|---|"]
        speed = ["| data | settings | samples | compress (MB/s) | oracle (ms) | greedy oracle (coefficients/s) | "
                 "decompress (MB/s) | decode + reconstruct (ms) |",
                 "|---|---|---:|---:|---:|---:|---:|---:|"]

        def speed_row(name, args, j, d):
            n = self.samples(name)
            t = j["timings_ms"]
            cms = t["compress"] - t.get("verify", 0.0)
            dms = d["timings_ms"]["decode"] + d["timings_ms"]["reconstruct"]
            greedy = "%.2f M" % (j["total_coefficients"] / 1e3 / t["oracle"]) if "greedy" in args else "—"
            speed.append("| %s | `%s` | %d | %.1f | %.0f | %s | %.1f | %.0f |" % (
                name.upper(), " ".join(args) or "(defaults: keep all, 12 bits)", n, 4 * n / 1e6 / (cms / 1e3), t["oracle"],
                greedy, 4 * n / 1e6 / (dms / 1e3), dms))

        for name, args, paper in paper_runs:
            try:
                j = self.compress(name, "paper", args, one_core=True)
            except RuntimeError as e:
                lines.append("| %s | `%s` | failed: %s | | | | | %s |" % (name, " ".join(args), str(e).splitlines()[-1], paper))
                continue
            p, _, d = self.decompress_score(name, j["file"], one_core=True)
            n = self.samples(name)
            lines.append("| %s | `%s` (%d levels) | %d | 1:%.1f | 1:%.1f | 1:%.1f | %.2f | %s |" % (
                name.upper(), " ".join(args), j["levels"], j["compressed_bytes"], j["ratio"],
                4 * n / j["compressed_bytes"], 8 * n / j["compressed_bytes"], p, paper))
            speed_row(name, args, j, d)
        for name, args in default_runs:
            j = self.compress(name, "default_%s" % args[-1], args, one_core=True)
            _, _, d = self.decompress_score(name, j["file"], one_core=True)
            speed_row(name, args, j, d)
        return ("### (3) The paper's settings\n\n" + "\n".join(lines) + "\n",
                "### (4) Speed on one core (taskset -c 0)\n\nMB/s of float32-equivalent input (4 bytes × samples) over "
                "the compressor's stages without `read`, `write` and the report's `verify` decode; decompress = "
                "`decode` + `reconstruct` (no file I/O). The paper-settings runs of (3), then the defaults "
                "(keep every coefficient, 12 bits) with each coder.\n\n" + "\n".join(speed) + "\n")


    # (6) ------------------------------------------------------------------------------------
    def sperr(self, name, rate):
        """SPERR (NCAR/SPERR, sperr2d / sperr3d given with --sperr2d / --sperr3d) at a fixed rate
        on float32 input; returns (bytes, PSNR of its float32 output) or None when absent."""
        exe = self.sperr_bins.get(len(self.dims[name]))
        if not exe:
            return None
        f32 = self.path(name + ".f32")
        if not os.path.exists(f32):
            self.orig[name].astype(np.float32).tofile(f32)
        stream = self.path("%s_%g.sperr" % (name, rate))
        dec = self.path("%s_%g_sperr.f32" % (name, rate))
        dims = [str(d) for d in self.dims[name]]
        run([exe, "-c", "--ftype", "32", "--dims"] + dims + ["--bpp", str(rate), "--bitstream", stream, f32])
        run([exe, "-d", "--decomp_f", dec, stream])
        out = np.fromfile(dec, dtype="<f4").astype(np.float64).reshape(self.orig[name].shape)
        return os.path.getsize(stream), psnr(self.orig[name], out)[0]

    ANCHOR_ROWS = [("default", []), ("`--coder bitplane`", ["--coder", "bitplane"]),
                   ("`--coder context`", ["--coder", "context"]), ("`--coder paper`", ["--coder", "paper"])]

    def anchors(self, name, rows):
        """Each peer at each anchor rate, then ours with `--psnr` at the peer's PSNR: bytes and
        the decoded PSNR (decompress's output in the source type), as a ratio of the peer's bytes."""
        log("anchors: " + name)
        peers = []
        for rate in RATES:
            sp = self.sperr(name, rate)
            if sp is not None:
                peers.append(("SPERR", rate, sp[0], sp[1]))
            if self.orig[name].ndim == 2:
                p, bpp = self.openjpeg(name, rate)
                peers.append(("OpenJPEG", rate, int(round(bpp * self.samples(name) / 8)), p))
        if len(self.dims[name]) not in self.sperr_bins:
            self.notes.append("(6) %s: SPERR absent (pass --sperr%dd PATH); %s" % (
                name.upper(), len(self.dims[name]),
                "OpenJPEG only" if self.orig[name].ndim == 2 else "no peer (OpenJPEG codes 2-D images only)"))
        elif self.orig[name].ndim != 2:
            self.notes.append("(6) %s: OpenJPEG codes 2-D images only; SPERR is the peer" % name.upper())
        lines = ["| anchor | peer: bytes, PSNR | " + " | ".join("%s: bytes, PSNR, ratio" % r[0] for r in rows) + " |",
                 "|---|---|" + "---|" * len(rows)]
        worst = {r[0]: {} for r in rows}
        for peer, rate, pbytes, ppsnr in peers:
            cells = []
            for label, extra in rows:
                tag = "an_%s_%g_%s" % (peer, rate, "_".join(extra).replace("-", "") or "default")
                t0 = time.perf_counter()
                j = self.compress(name, tag, ["--psnr", "%.2f" % ppsnr] + extra)
                dt = time.perf_counter() - t0
                p, _, _ = self.decompress_score(name, j["file"])
                ratio = j["compressed_bytes"] / pbytes
                worst[label][rate] = max(worst[label].get(rate, 0), ratio)
                log("  %s %s %g bpv (%.2f dB, %d B) %s: %d B, %.2f dB, %.2fx, %.0f s" % (
                    name, peer, rate, ppsnr, pbytes, label, j["compressed_bytes"], p, ratio, dt))
                cells.append("%d, %.2f, **%.2f×** (%.0f s)" % (j["compressed_bytes"], p, ratio, dt))
            lines.append("| %g bpv | %s: %d, %.2f | %s |" % (rate, peer, pbytes, ppsnr, " | ".join(cells)))
        summary = ["| ours | " + " | ".join("%g bpv" % r for r in RATES) + " |", "|---|" + "---:|" * len(RATES)]
        for label, _ in rows:
            summary.append("| %s | %s |" % (label, " | ".join(
                "%.2f×" % worst[label][r] if r in worst[label] else "—" for r in RATES)))
        shape = "×".join(str(d) for d in self.dims[name])
        return ("### (6) Default settings against the peers, %s (%s)\n\nEach peer at each anchor rate, then "
                "`splinewave compress IN -o OUT --psnr P` at the peer's PSNR P (given to 0.01 dB): our bytes, our "
                "decoded PSNR (the `decompress` output in the source type, scored here) and the ratio of our bytes "
                "to the peer's (≤ 1.00 means we are smaller), with our compress time.\n\n%s\n\nWorst ratio "
                "against the peers at each anchor:\n\n%s\n" % (name.upper(), shape, "\n".join(lines), "\n".join(summary)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build-cli/bin/splinewave")
    ap.add_argument("--data", default="sample_data")
    ap.add_argument("--work", default=None, help="scratch folder (default: a new temporary folder)")
    ap.add_argument("--dem-only", action="store_true", help="skip the MRI (quick check)")
    ap.add_argument("--only", choices=["table1", "rd", "bound", "paper", "anchors"],
                    help="run one section: (1), (2) + (5), (5) (needs the (2) runs), (3)+(4) or (6)")
    ap.add_argument("--sperr2d", default=None, help="SPERR's sperr2d (NCAR/SPERR, built in a scratch folder)")
    ap.add_argument("--sperr3d", default=None, help="SPERR's sperr3d")
    ap.add_argument("--anchor-rows", default="default,bitplane,context,paper",
                    help="(6): which of ours to run at the peers' PSNR (default,bitplane,context,paper)")
    args = ap.parse_args()
    for tool in ["gzip", "bzip2", "zstd", "xz", "zfp", "opj_compress", "opj_decompress"]:
        if not shutil.which(tool):
            sys.exit("missing %s: run scripts/install_deps.sh --with-peers" % tool)
    t0 = time.perf_counter()
    b = Bench(args)
    b.sperr_bins = {}
    for rank, exe in ((2, args.sperr2d), (3, args.sperr3d)):
        if exe and os.access(exe, os.X_OK):
            b.sperr_bins[rank] = os.path.abspath(exe)
        else:
            log("SPERR %dd: %s" % (rank, "not executable: " + exe if exe else "absent (no --sperr%dd)" % rank))
    out = []
    if args.only == "anchors":
        wanted = args.anchor_rows.split(",")
        rows = [r for r in Bench.ANCHOR_ROWS if (r[1][-1] if r[1] else "default") in wanted]
        for name in (["dem"] if b.dem_only else ["dem", "mri"]):
            out.append(b.anchors(name, rows))
        if b.notes:
            out.append("Notes:\n\n" + "\n".join("- " + n for n in b.notes) + "\n")
        out.append("Total benchmark time: %.0f s (work folder %s).\n" % (time.perf_counter() - t0, b.work))
        print("\n".join(out))
        return
    if not b.dem_only and args.only in (None, "table1"):
        out.append(b.table1())
    if args.only == "table1":
        print("\n".join(out))
        return
    if args.only in (None, "rd", "bound"):
        for name in (["dem"] if b.dem_only else ["dem", "mri"]):
            text, kept = b.rate_distortion(name)
            if args.only != "bound":
                out.append(text)
            out.append(b.transform_bound(name, kept))
    if args.only in ("rd", "bound"):
        print("\n".join(out))
        return
    paper, speed = b.paper_settings()
    out += [paper, speed]
    if b.notes:
        out.append("Notes:\n\n" + "\n".join("- " + n for n in b.notes) + "\n")
    out.append("Total benchmark time: %.0f s (work folder %s).\n" % (time.perf_counter() - t0, b.work))
    print("\n".join(out))


if __name__ == "__main__":
    main()
