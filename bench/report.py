"""Turns hamilton_bench's JSON, hamilton_drift's CSV, hamilton_convergence's and hamilton_splines' CSV into
markdown tables and plots.

Usage: /usr/bin/python3 bench/report.py DIR   (reads DIR/bench.json, DIR/drift.csv,
DIR/convergence.csv and DIR/splines.csv where present; writes DIR/bench.md, DIR/drift.md,
DIR/drift.png, DIR/convergence.md, DIR/convergence.png, DIR/splines.md and DIR/splines.png;
lie.md and parity.md from the Jacobian and AlignVectors families). Every ratio is between two medians
of the same run.
"""
import csv
import json
import re
import sys
from collections import defaultdict
from pathlib import Path

NAME = re.compile(r"^(\w+?)_(\w+)<(float|double)>(?:/(\d+))?$")


def load_bench(path):
    doc = json.loads(path.read_text())
    med = {}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        peak = re.match(r"^(FmaPeak|SqrtPeak|DivPeak)<(float|double)>$", b["run_name"])
        if peak:
            med[(peak.group(1), None, peak.group(2), None)] = b
            continue
        m = NAME.match(b["run_name"])
        if not m:
            continue
        op, impl, scalar, n = m.group(1), m.group(2), m.group(3), m.group(4)
        med[(op, impl, scalar, int(n) if n else None)] = b
    return doc["context"], med


def rate(med, op, impl, scalar, n=None):
    b = med.get((op, impl, scalar, n))
    return b["items_per_second"] if b else None


def fmt_rate(r):
    return "—" if r is None else (f"{r / 1e9:.2f} G/s" if r >= 1e9 else f"{r / 1e6:.0f} M/s")


def ratio(a, b):
    return "—" if a is None or b is None else f"{a / b:.2f}×"


def verdict(value, floor):
    """A ratio floor is met at or above it; within 5 % below it is a tie (this machine's
    noise between runs is of that order); a percentage floor (below 1) has no tie band."""
    if value is None:
        return "not measured"
    if value >= floor:
        return "met"
    if floor >= 1 and value >= 0.95 * floor:
        return f"tie ({value:.2f}×)"
    return f"**missed** ({value:.2f}×)"


# Multiply-add slots per element (the multiplications; bench/common.hpp's counts for the
# scalar forms): the FMA-bound limit is FmaPeak / slots.
FMA_SLOTS = {
    "Compose": {"float": 16, "double": 16},
    "Rotate": {"float": 15, "double": 15},  # the batch path, Eigen's form
    "RotatePerElement": {"float": 18, "double": 18},
    "ToMatrix": {"float": 12, "double": 12},
    "Slerp": {"float": 65, "double": 95},
}
# Square roots and divider instructions per element, as compiled (the divider-bound
# operations): Normalize's four divisions by one norm are packed, one divps for float and
# two divpd for double.
DIVIDER_OPS = {
    "FromMatrix": {"float": (1, 1), "double": (1, 1)},
    "Normalize": {"float": (1, 1), "double": (1, 2)},
}


def context_line(ctx, med):
    caches = ", ".join(f"L{c['level']} {c['type'][0].lower()} {c['size'] // 1024} KiB" for c in ctx.get("caches", []))
    return (f"Run {ctx.get('date', '?')} on {ctx.get('host_name', '?')}: {ctx.get('num_cpus', '?')} CPUs at "
            f"{ctx.get('mhz_per_cpu', '?')} MHz ({caches}); built with {ctx.get('hamilton_flags', '?')}; "
            f"contenders: {ctx.get('contenders', '?')}. Medians of {med and next(iter(med.values())).get('repetitions', '?')} "
            "repetitions with random interleaving; every ratio is between two medians of this run.\n")


def bench_report(ctx, med):
    out = [context_line(ctx, med)]

    peers = ["Eigen", "Glm", "Qvm"]
    out.append("### Concatenation: quaternion product against 3×3 matrix product\n")
    out.append("Predicted cost ratio matrix / quaternion: 27 mul + 18 add against 16 mul + 12 add, "
               "1.61× in flops (1.69× counting multiplications, which is also the count with FMA).\n")
    out.append("| operation | N | scalar | Hamilton | HamiltonBatch | Eigen | Glm | Qvm | Hamilton / fastest peer | "
               "HamiltonMatrix | EigenMatrix | GlmMatrix | quaternion / matrix, hamilton (measured; predicted 1.61×) |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    floors = []
    for op in ["Compose", "ComposeChain"]:
        ns = sorted({k[3] for k in med if k[0] == op})
        for n in ns:
            for s in ["float", "double"]:
                h = rate(med, op, "Hamilton", s, n)
                hb = rate(med, op, "HamiltonBatch", s, n)
                pr = {p: rate(med, op, p, s, n) for p in peers}
                present = [v for v in pr.values() if v is not None]
                fastest = max(present) if present else None
                hm = rate(med, op, "HamiltonMatrix", s, n)
                out.append(f"| {op} | {n} | {s} | {fmt_rate(h)} | {fmt_rate(hb)} | {fmt_rate(pr['Eigen'])} | "
                           f"{fmt_rate(pr['Glm'])} | {fmt_rate(pr['Qvm'])} | {ratio(h, fastest)} | {fmt_rate(hm)} | "
                           f"{fmt_rate(rate(med, op, 'EigenMatrix', s, n))} | {fmt_rate(rate(med, op, 'GlmMatrix', s, n))} | "
                           f"{ratio(h, hm)} |")
                if op == "Compose" and h and fastest:
                    floors.append((f"Compose_Hamilton ≥ fastest of Eigen, glm, QVM ({s}, N = {n})", h / fastest, 1.0))
                if op == "ComposeChain" and h and pr["Eigen"]:
                    floors.append((f"ComposeChain_Hamilton ≥ Eigen ({s}, N = {n})", h / pr["Eigen"], 1.0))
    out.append("")

    out.append("### Batch paths against this machine's FMA-bound peak\n")
    out.append("FmaPeak measures multiply-add slots per second in the batch paths' vector width (12 independent "
               "chains of acc = acc·a + b; one FMA per slot when the build has FMA, else a multiplication and an "
               "addition on separate pipes). Compose needs 16 slots per product (its 16 multiplications), the "
               "per-element rotate 15, slerp 65 (float) or 95 (double), its multiplications: the dot product, "
               "|b' - a|^2, the four Estrin polynomials with their shared powers, and the combination and "
               "renormalisation; so peak = FmaPeak / slots. Slerp has no square root or division, so this peak "
               "is its limit too.\n")
    out.append("| operation | N | scalar | measured | FMA-bound peak | fraction of peak |")
    out.append("|---|---|---|---|---|---|")
    for op in ["Compose", "Rotate", "Slerp"]:
        for n in sorted({k[3] for k in med if k[0] == op and k[1] == "HamiltonBatch"}, key=lambda x: x or 0):
            for s in ["float", "double"]:
                slots = FMA_SLOTS[op][s]
                r = rate(med, op, "HamiltonBatch", s, n)
                fb = med.get(("FmaPeak", None, s, None))
                peak = fb["items_per_second"] / slots if fb else None
                frac = None if r is None or peak is None else r / peak
                out.append(f"| {op}_HamiltonBatch | {n or 1024} | {s} | {fmt_rate(r)} | {fmt_rate(peak)} | "
                           f"{'—' if frac is None else f'{100 * frac:.0f} %'} |")
                if op == "Compose" and n is not None and n <= 1024 and frac is not None:
                    floors.append((f"Compose_HamiltonBatch ≥ 50 % of the FMA-bound peak ({s}, N = {n})", frac, 0.5))
    out.append("")

    out.append("### Single operations against Eigen (and glm, Boost.QVM), N = 1024\n")
    out.append("| operation | scalar | Hamilton | HamiltonBatch | HamiltonEigenTyped | Eigen | Glm | Qvm | "
               "Hamilton / Eigen | Batch / Eigen | EigenTyped / Hamilton |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|")
    single_floor = {"Rotate": 1.0, "ToMatrix": 1.0, "Normalize": 1.0, "FromMatrix": 1.0, "Slerp": 2.0}
    for op in ["Rotate", "ToMatrix", "FromMatrix", "Normalize", "Slerp"]:
        for s in ["float", "double"]:
            h, hb, he, e = (rate(med, op, i, s) for i in ["Hamilton", "HamiltonBatch", "HamiltonEigenTyped", "Eigen"])
            out.append(f"| {op} | {s} | {fmt_rate(h)} | {fmt_rate(hb)} | {fmt_rate(he)} | {fmt_rate(e)} | "
                       f"{fmt_rate(rate(med, op, 'Glm', s))} | {fmt_rate(rate(med, op, 'Qvm', s))} | {ratio(h, e)} | "
                       f"{ratio(hb, e)} | {ratio(he, h)} |")
            if op == "Slerp":
                floors.append((f"Slerp_Hamilton (per element) ≥ 2× Eigen ({s})", h / e if h and e else None, 2.0))
                floors.append((f"Slerp_HamiltonBatch ≥ 3× Eigen ({s})", hb / e if hb and e else None, 3.0))
            elif h and e:
                floors.append((f"{op}_Hamilton ≥ {single_floor[op]}× Eigen ({s})", h / e, single_floor[op]))
            if he and h:
                floors.append((f"{op}: Eigen-typed call within 5 % of the literal-type call ({s})", he / h, 0.95))
    out.append("")

    out.append("### Single operations against this machine's limit, N = 1024\n")
    out.append("The limit of an operation bound by arithmetic is FmaPeak / its multiply-add slots (its "
               "multiplications, bench/common.hpp's counts: Rotate 18, ToMatrix 12; Slerp 65 or 95, as above). "
               "FmaPeak is in the batch paths' vector width, which per-element code does not reach, so these "
               "fractions are small by construction. The limit of an operation that queues on the divider is "
               "1 / (r / SqrtPeak + d / DivPeak), with r square roots and d divider instructions per element "
               "as compiled in this build: FromMatrix's common path r = 1, d = 1; Normalize r = 1 and its four "
               "divisions by one norm, packed: d = 1 (one divps) for float, 2 (two divpd) for double. SqrtPeak and DivPeak are scalar instructions per "
               "second; the divider is one unit, so the two times add.\n")
    out.append("| operation | scalar | Hamilton | bound by | limit | fraction of limit | Eigen | Eigen's fraction |")
    out.append("|---|---|---|---|---|---|---|---|")
    for op in ["Rotate", "ToMatrix", "Slerp", "FromMatrix", "Normalize"]:
        for s in ["float", "double"]:
            if op in DIVIDER_OPS:
                r, d = DIVIDER_OPS[op][s]
                sq, dv = med.get(("SqrtPeak", None, s, None)), med.get(("DivPeak", None, s, None))
                limit = None if sq is None or dv is None else 1 / (r / sq["items_per_second"] +
                                                                  d / dv["items_per_second"])
                bound = f"divider, {r} sqrt + {d} div"
            else:
                slots = FMA_SLOTS["RotatePerElement" if op == "Rotate" else op][s]
                pk = med.get(("FmaPeak", None, s, None))
                limit = pk["items_per_second"] / slots if pk else None
                bound = f"FmaPeak / {slots}"
            h, e = rate(med, op, "Hamilton", s), rate(med, op, "Eigen", s)
            frac = "—" if h is None or limit is None else f"{100 * h / limit:.0f} %"
            efrac = "—" if e is None or limit is None else f"{100 * e / limit:.0f} %"
            out.append(f"| {op} | {s} | {fmt_rate(h)} | {bound} | {fmt_rate(limit)} | {frac} | {fmt_rate(e)} | "
                       f"{efrac} |")
    out.append("")

    out.append("### RotateMany: n points by one rotation (ns per call, conversion included)\n")
    impls = ["Hamilton", "HamiltonMatrix", "HamiltonBatch", "Eigen", "EigenMatrix"]
    out.append("| n | scalar | " + " | ".join(impls) + " |")
    out.append("|---|---|" + "---|" * len(impls))
    cross = {}
    for s in ["float", "double"]:
        ns = sorted({k[3] for k in med if k[0] == "RotateMany" and k[2] == s})
        for n in ns:
            cells = []
            for i in impls:
                b = med.get(("RotateMany", i, s, n))
                cells.append("—" if b is None else f"{n / b['items_per_second'] * 1e9:.1f}")
            out.append(f"| {n} | {s} | " + " | ".join(cells) + " |")
        for lib, q, m in [("hamilton", "Hamilton", "HamiltonMatrix"), ("Eigen", "Eigen", "EigenMatrix")]:
            first = None
            for n in ns:
                rq, rm = rate(med, "RotateMany", q, s, n), rate(med, "RotateMany", m, s, n)
                if rq and rm and rm > rq and all(
                        (rate(med, "RotateMany", m, s, k) or 0) > (rate(med, "RotateMany", q, s, k) or 0)
                        for k in ns if k >= n):
                    first = n
                    break
            cross[(lib, s)] = first
    out.append("")
    out.append("Crossover (the smallest n from which the matrix form is faster at every measured n): " + "; ".join(
        f"{lib} {s}: n = {v if v is not None else 'none'}" for (lib, s), v in cross.items()) + ".\n")

    out.append("### Floors\n")
    out.append("| floor | measured | verdict |")
    out.append("|---|---|---|")
    for name, value, floor in floors:
        shown = "—" if value is None else (f"{100 * value:.0f} %" if floor == 0.5 else f"{value:.2f}×")
        out.append(f"| {name} | {shown} | {verdict(value, floor)} |")
    out.append("")
    return "\n".join(out)


def lie_report(ctx, med):
    """The Jacobian_* and Integrate_* families (bench/lie.cpp), as ns per element and ratios."""
    def ns(op, impl, scalar):  # NAME splits "Jacobian_RightSO3_Hamilton" as Jacobian, RightSO3_Hamilton
        head, rest = op.split("_", 1)
        r = rate(med, head, f"{rest}_{impl}", scalar, None)
        return None if r is None else 1e9 / r
    out = [context_line(ctx, med), "",
           "### SO(3) and SE(3) Jacobians against the same closed forms on Eigen types, N = 1024",
           "",
           "| Jacobian | scalar | hamilton (ns) | Eigen (ns) | Eigen / hamilton (speed-up) |",
           "|---|---|---|---|---|"]
    for op, name in [("Jacobian_RightSO3", "SO(3) Jr"), ("Jacobian_RightInverseSO3", "SO(3) Jr⁻¹"),
                     ("Jacobian_LeftSE3", "SE(3) Jl")]:
        for sc in ["float", "double"]:
            h, e = ns(op, "Hamilton", sc), ns(op, "Eigen", sc)
            cell = lambda v: "—" if v is None else f"{v:.1f}"
            out.append(f"| {name} | {sc} | {cell(h)} | {cell(e)} | {ratio(e, h)} |")
    out += ["", "### Exp, Log and right Jacobians of every group against the same closed forms on Eigen "
            "types (bench/lie_groups.cpp), N = 1024", "",
            "| group | operation | scalar | hamilton (ns) | Eigen (ns) | Eigen / hamilton (speed-up) |",
            "|---|---|---|---|---|---|"]
    for g, label in [("SO2", "SO(2)"), ("SE2", "SE(2)"), ("SO3", "SO(3)"), ("SE3", "SE(3)"),
                     ("Sim3", "Sim(3)"), ("SE23", "SE_2(3)")]:
        for op, name in [(f"Exp_{g}", "Exp"), (f"Log_{g}", "Log"), (f"Jacobian_Right{g}", "Jr"),
                         (f"Jacobian_RightInverse{g}", "Jr⁻¹")]:
            for sc in ["float", "double"]:
                h, e = ns(op, "Hamilton", sc), ns(op, "Eigen", sc)
                if h is None and e is None:
                    continue
                cell = lambda v: "—" if v is None else f"{v:.1f}"
                out.append(f"| {label} | {name} | {sc} | {cell(h)} | {cell(e)} | {ratio(e, h)} |")
    out += ["", "### Attitude integrators, one step each, N = 1024", "",
            "| step | scalar | ns | cost against the first-order step |", "|---|---|---|---|"]
    for op, name in [("Integrate_Magnus4", "Magnus, fourth order"), ("Integrate_ConstantRate", "q Exp(w dt)"),
                     ("Integrate_FirstOrder", "q + dt q', renormalised")]:
        for sc in ["float", "double"]:
            v, base = ns(op, "Hamilton", sc), ns("Integrate_FirstOrder", "Hamilton", sc)
            out.append(f"| {name} | {sc} | {'—' if v is None else f'{v:.1f}'} | {ratio(v, base)} |")
    out.append("")
    return "\n".join(out)


def parity_report(ctx, med):
    """AlignVectors_* and the spline evaluations (bench/alignment.cpp): ns per call and ratios."""
    out = [context_line(ctx, med), "",
           "### align_vectors against the Kabsch solution on Eigen (JacobiSVD), one call",
           "",
           "EigenSVD returns the rotation only; EigenSVDRssd adds the residual pass for rssd, "
           "so that it returns what align_vectors does but the sensitivity matrix.",
           "",
           "| n | scalar | hamilton (ns) | EigenSVD (ns) | EigenSVDRssd (ns) | EigenSVD / hamilton (speed-up) | "
           "EigenSVDRssd / hamilton |",
           "|---|---|---|---|---|---|---|"]
    def call_ns(impl, sc, n):
        r = rate(med, "AlignVectors", impl, sc, n)
        return None if r is None else 1e9 * n / r
    cell = lambda v: "—" if v is None else f"{v:.0f}"
    for n in [3, 10, 100, 1000]:
        for sc in ["float", "double"]:
            h, e, er = call_ns("Hamilton", sc, n), call_ns("EigenSVD", sc, n), call_ns("EigenSVDRssd", sc, n)
            out.append(f"| {n} | {sc} | {cell(h)} | {cell(e)} | {cell(er)} | {ratio(e, h)} | {ratio(er, h)} |")
    out += ["", "### Spline evaluation, per call (50 keys, 1024 random times)", "",
            "| evaluation | scalar | ns | squad_spline / this |", "|---|---|---|---|"]
    for op, name in [("RotationSplineEval", "RotationSpline value"), ("RotationSplineRate", "RotationSpline angular_rate"),
                     ("SquadSplineEval", "squad_spline value")]:
        for sc in ["float", "double"]:
            r, sq = rate(med, op, "Hamilton", sc), rate(med, "SquadSplineEval", "Hamilton", sc)
            v = None if r is None else 1e9 / r
            out.append(f"| {name} | {sc} | {'—' if v is None else f'{v:.1f}'} | {ratio(r, sq)} |")
    out.append("")
    return "\n".join(out)


def ceres_report(path):
    """hamilton_bench_ceres's JSON: the three manifolds on one problem, medians."""
    doc = json.loads(path.read_text())
    med = {b["run_name"]: b for b in doc["benchmarks"] if b.get("aggregate_name") == "median"}
    ctx = doc["context"]
    out = [f"Run {ctx['date']} on {ctx['host_name']}: {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz; "
           "medians of the repetitions, every ratio between two medians of this run.", "",
           "| benchmark | hamilton::UnitQuaternionManifold | ceres::EigenQuaternionManifold | "
           "AutoDiffManifold (hamilton functor) | Ceres' own / hamilton | autodiff / hamilton |",
           "|---|---|---|---|---|---|"]
    for fam, unit in [("Solve", "ms"), ("Plus", "ns")]:
        t = {k: med.get(f"{fam}_{k}Manifold") for k in ["Hamilton", "Ceres", "AutoDiff"]}
        if not all(t.values()):
            continue
        def sec(b):
            scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1}[b["time_unit"]]
            return b["real_time"] * scale
        if fam == "Plus":  # per call: 1024 calls per iteration
            cells = [f"{sec(t[k]) / 1024 * 1e9:.1f} ns" for k in ["Hamilton", "Ceres", "AutoDiff"]]
            label = "Plus + PlusJacobian, per call"
        else:
            cells = [f"{sec(t[k]) * 1e3:.2f} ms ({int(t[k].get('iterations', 0))} it.)" for k in
                     ["Hamilton", "Ceres", "AutoDiff"]]
            label = "rotation averaging, 200 nodes, one solve"
        out.append(f"| {label} | " + " | ".join(cells) +
                   f" | {sec(t['Ceres']) / sec(t['Hamilton']):.2f}× | {sec(t['AutoDiff']) / sec(t['Hamilton']):.2f}× |")
    out.append("")
    return "\n".join(out)


def load_drift(path):
    rows = list(csv.DictReader(path.open()))
    for r in rows:
        for k in ["orthogonality_error", "det_error", "angle_error", "ns_per_step"]:
            r[k] = float(r[k])
        r["steps"] = int(r["steps"])
        r["every"] = int(r["every"])
    return rows


def label(r):
    return r["method"] + (f" /{r['every']}" if r["every"] else "")


def drift_report(rows):
    last = max(r["steps"] for r in rows)
    out = [f"Drift after {last:,} steps (angle error against the double-double product of the same rounded steps; "
           "orthogonality error |MᵀM − I|_F; ns per step of the method's own work).\n"]
    out.append("| precision | step | method | every | angle error (rad) | orthogonality error | det − 1 | ns/step |")
    out.append("|---|---|---|---|---|---|---|---|")
    for r in rows:
        if r["steps"] == last:
            ns = "—" if r["method"].endswith("_exact") else f"{r['ns_per_step']:.1f}"
            out.append(f"| {r['precision']} | {r['step']} | {r['method']} | {r['every'] or '—'} | {r['angle_error']:.2e} | "
                       f"{r['orthogonality_error']:.2e} | {r['det_error']:+.2e} | {ns} |")
    out.append("")
    return "\n".join(out)


def drift_plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [(p, s) for s in ["random_small", "constant_axis"] for p in ["float", "double"]]
    fig, axes = plt.subplots(2, 4, figsize=(20, 9), sharex=True)
    series = defaultdict(list)
    for r in rows:
        series[(r["precision"], r["step"], label(r))].append(r)
    labels = sorted({label(r) for r in rows})
    colours = {"matrix_raw": "black", "matrix_gram_schmidt": "tab:blue", "matrix_nearest": "tab:green",
               "matrix_newton_higham": "tab:red", "matrix_first_order": "tab:purple", "quaternion_raw": "tab:orange",
               "quaternion_normalize": "tab:brown", "matrix_exact": "0.6", "quaternion_exact": "0.6"}
    for col, (p, s) in enumerate(panels):
        for row, (key, title) in enumerate([("angle_error", "angle error (rad)"),
                                            ("orthogonality_error", "orthogonality error")]):
            ax = axes[row][col]
            for l in labels:
                pts = sorted(series.get((p, s, l), []), key=lambda r: r["steps"])
                if not pts or (key == "angle_error" and pts[0]["method"].endswith("_exact")):
                    continue  # the reference's angle to itself is zero
                xs = [r["steps"] for r in pts if abs(r[key]) > 0]
                ys = [abs(r[key]) for r in pts if abs(r[key]) > 0]
                if xs:
                    method, every = pts[0]["method"], pts[0]["every"]
                    ax.loglog(xs, ys, "--" if every == 100 else "-", color=colours.get(method, "tab:gray"),
                              marker="s" if method.startswith("quaternion") else "o", markersize=3,
                              linewidth=2.2 if every == 0 else 1.2, label=l)
            ax.set_title(f"{p}, {s.replace('_', ' ')}: {title}", fontsize=10)
            ax.grid(True, which="major", alpha=0.3)
            if row == 1:
                ax.set_xlabel("steps")
    handles, names = axes[1][0].get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncol=7, fontsize=9)
    fig.suptitle("hamilton_drift: error after n products (thick: raw; thin solid: corrected every step; dashed: every 100; squares: quaternion; grey: the double-double reference)")
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    fig.savefig(png, dpi=90)


def load_convergence(path):
    rows = list(csv.DictReader(path.open()))
    for r in rows:
        r["steps"] = int(r["steps"])
        r["dt"] = float(r["dt"])
        r["error"] = float(r["error"])
    return rows


def convergence_report(rows):
    """Errors and the ratio of successive errors (dt halved) per rate and method."""
    out = ["Attitude error after t = 1 s against the step size (hamilton_convergence; rad, against a "
           "long-double Runge–Kutta solution). The ratio is the error at dt over the error at dt/2: "
           "16 for a fourth-order method, 4 for second, 2 for first.\n"]
    for rate in ["linear", "smooth"]:
        methods = [m for m in ["magnus4", "midpoint", "first_order", "euler"]
                   if any(r["rate"] == rate and r["method"] == m for r in rows)]
        out.append(f"**{rate} rate**\n")
        out.append("| steps | " + " | ".join(f"{m} error | ratio" for m in methods) + " |")
        out.append("|---|" + "---|---|" * len(methods))
        by = {(r["method"], r["steps"]): r["error"] for r in rows if r["rate"] == rate}
        for n in sorted({r["steps"] for r in rows if r["rate"] == rate}):
            cells = []
            for m in methods:
                e = by[(m, n)]
                prev = by.get((m, n // 2))
                cells.append(f"{e:.2e} | " + (f"{prev / e:.2f}" if prev and e > 0 else "—"))
            out.append(f"| {n} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out)


def convergence_plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    colours = {"magnus4": "tab:red", "midpoint": "tab:blue", "first_order": "tab:green", "euler": "tab:gray"}
    for ax, rate in zip(axes, ["linear", "smooth"]):
        for m, c in colours.items():
            pts = sorted((r["dt"], r["error"]) for r in rows if r["rate"] == rate and r["method"] == m and r["error"] > 0)
            if pts:
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "-o", color=c, markersize=3, label=m)
        ax.set_title(f"{rate} rate", fontsize=10)
        ax.set_xlabel("dt (s)")
        ax.grid(True, which="major", alpha=0.3)
    axes[0].set_ylabel("attitude error at t = 1 s (rad)")
    axes[0].legend(fontsize=9)
    fig.suptitle("hamilton_convergence: integrate_body against the step size")
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def load_splines(path):
    rows = list(csv.DictReader(path.open()))
    for r in rows:
        for k in ("t", "rate", "acceleration", "deviation"):
            r[k] = float(r[k])
    return rows


def splines_report(rows):
    """Per method: the largest rate, acceleration and deviation, and the largest change of
    the acceleration across an interior key, between the samples on either side (0.005
    apart: a C^2 curve changes by its jerk times that, squad's C^1 curve jumps)."""
    out = ["RotationSpline and squad_spline through the same eight keys at unit spacing "
           "(hamilton_splines; rates in rad per unit time, deviation in rad from the slerp "
           "polyline through the keys).\n",
           "| method | max rate | max acceleration | largest acceleration jump at a key | max deviation |",
           "|---|---|---|---|---|"]
    for m in ["rotation_spline", "squad_spline"]:
        pts = sorted((r["t"], r) for r in rows if r["method"] == m)
        jump = 0.0
        for k in range(1, round(pts[-1][0])):
            before = max((p for p in pts if p[0] < k), key=lambda p: p[0])[1]
            after = min((p for p in pts if p[0] > k), key=lambda p: p[0])[1]
            jump = max(jump, abs(after["acceleration"] - before["acceleration"]))
        out.append(f"| {m} | {max(p[1]['rate'] for p in pts):.3f} | "
                   f"{max(p[1]['acceleration'] for p in pts):.3f} | {jump:.3f} | "
                   f"{max(p[1]['deviation'] for p in pts):.4f} |")
    out.append("")
    return "\n".join(out)


def splines_plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    colours = {"rotation_spline": "tab:red", "squad_spline": "tab:blue"}
    for m, c in colours.items():
        pts = sorted((r["t"], r) for r in rows if r["method"] == m)
        t = [p[0] for p in pts]
        for ax, key in zip(axes, ["rate", "acceleration", "deviation"]):
            ax.plot(t, [p[1][key] for p in pts], color=c, linewidth=1, label=m)
    axes[0].set_ylabel("|angular rate| (rad/s)")
    axes[1].set_ylabel("|angular acceleration| (rad/s²)")
    axes[2].set_ylabel("angle to the slerp polyline (rad)")
    axes[2].set_xlabel("t (keys at 0, 1, ..., 7)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        for k in range(8):
            ax.axvline(k, color="gray", linewidth=0.5, alpha=0.5)
    axes[0].legend(fontsize=9)
    fig.suptitle("hamilton_splines: RotationSpline (C²) and squad_spline (C¹) through the same keys")
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def main():
    d = Path(sys.argv[1] if len(sys.argv) > 1 else "build/bench/results")
    if (d / "bench.json").exists():
        ctx, med = load_bench(d / "bench.json")
        if any(k[0] in ("Rotate", "Compose", "Slerp") for k in med):
            (d / "bench.md").write_text(bench_report(ctx, med))
            print(f"wrote {d / 'bench.md'}")
        if any(k[0] == "Jacobian" for k in med):
            (d / "lie.md").write_text(lie_report(ctx, med))
            print(f"wrote {d / 'lie.md'}")
        if any(k[0] == "AlignVectors" for k in med):
            (d / "parity.md").write_text(parity_report(ctx, med))
            print(f"wrote {d / 'parity.md'}")
    if (d / "ceres.json").exists():
        (d / "ceres.md").write_text(ceres_report(d / "ceres.json"))
        print(f"wrote {d / 'ceres.md'}")
    if (d / "drift.csv").exists():
        rows = load_drift(d / "drift.csv")
        (d / "drift.md").write_text(drift_report(rows))
        drift_plot(rows, d / "drift.png")
        print(f"wrote {d / 'drift.md'} and {d / 'drift.png'}")
    if (d / "convergence.csv").exists():
        rows = load_convergence(d / "convergence.csv")
        (d / "convergence.md").write_text(convergence_report(rows))
        convergence_plot(rows, d / "convergence.png")
        print(f"wrote {d / 'convergence.md'} and {d / 'convergence.png'}")
    if (d / "splines.csv").exists():
        rows = load_splines(d / "splines.csv")
        (d / "splines.md").write_text(splines_report(rows))
        splines_plot(rows, d / "splines.png")
        print(f"wrote {d / 'splines.md'} and {d / 'splines.png'}")


if __name__ == "__main__":
    main()
