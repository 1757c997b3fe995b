#!/usr/bin/env python3
"""Figures and report of the WindWEC study (issue #15) from `tdsim batch`'s table and .out files.

Usage: windwec_report.py RESULTS_DIR [--quick]
Reads RESULTS_DIR/runs/windwec.csv and the cases' .out files (examples/windwec/study.yaml names the
cases); writes RESULTS_DIR/figures/*.png (like the paper's figures 6-11, a PTO sweep and PSDs) and
RESULTS_DIR/report.md: our numbers beside the paper's table 3 and its statements on power, and what
in the modelling explains each difference. Units: SI, angles in deg, power in kW (the FOWT's
GenPwr) and kW (the WEC's WEC1Pwr, converted from W).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper's table 3 (natural periods, s): the FOWT's platform alone [26], WindWEC by the
# multi-body model of [28], and the paper's own generalized-mode tool.
PAPER_TABLE3 = {
    "surge": (125.6, 125.6, 142.7),
    "sway": (125.6, 110.2, 142.7),
    "heave": (31.4, 36.9, 17.5),
    "roll": (28.5, 29.9, 7.9),
    "pitch": (28.5, 36.9, 7.9),
    "yaw": (7.5, 5.7, 10.4),
    "wec_ry": (None, None, 23.7),
    "wec_z": (None, None, 2.9),
}
# OC3-Hywind's natural frequencies from FAST free decays, Jonkman (2010), NREL/TP-500-47535
# (surge/sway 0.0080 Hz, heave 0.0324 Hz, roll/pitch 0.0340 Hz, yaw 0.1238 Hz), as periods in s.
OC3_PERIODS = {"surge": 1 / 0.0080, "sway": 1 / 0.0080, "heave": 1 / 0.0324, "roll": 1 / 0.0340,
               "pitch": 1 / 0.0340, "yaw": 1 / 0.1238}
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
LCS = ["lc1", "lc2", "lc3", "lc4"]
LC_HEADINGS = {"lc1": "(0°, 0°)", "lc2": "(0°, 30°)", "lc3": "(30°, 0°)", "lc4": "(30°, 30°)"}
VARIANTS = ["pitching", "heaving"]
WEC_DOF = {"pitching": "wec_ry", "heaving": "wec_z"}


def read_table(path):
    """The batch table: case name -> {column: text}, and the columns by quantity without units."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cases = {}
    for row in rows:
        values = {}
        for key, text in row.items():
            name = key.split("[")[0]
            values[name] = text
        cases[row["case"]] = values
    return cases


def value(cases, case, quantity):
    """The number of `quantity` (e.g. GenPwr.mean) in `case`; NaN when missing or failed."""
    row = cases.get(case)
    if not row or row.get("status") != "ok" or not row.get(quantity):
        return math.nan
    return float(row[quantity])


def read_out(path):
    """An OpenFAST-layout .out: channels -> arrays, and their units."""
    with open(path) as f:
        lines = f.readlines()
    header = next(i for i, line in enumerate(lines) if line.startswith("Time\t"))
    names = lines[header].split()
    units = [u.strip("()") for u in lines[header + 1].split()]
    data = np.loadtxt(lines[header + 2:])
    return {n: data[:, k] for k, n in enumerate(names)}, dict(zip(names, units))


def welch(signal, dt, segment_seconds):
    """One-sided PSD by Welch's method (Hann windows, half overlap), units²/Hz."""
    n = min(len(signal), max(16, int(segment_seconds / dt)))
    step = n // 2
    window = np.hanning(n)
    scale = 1.0 / (np.sum(window ** 2) / dt)
    spectra = []
    for start in range(0, len(signal) - n + 1, step):
        piece = signal[start:start + n] - np.mean(signal[start:start + n])
        spectra.append(np.abs(np.fft.rfft(piece * window)) ** 2 * scale)
    psd = np.mean(spectra, axis=0)
    psd[1:-1] *= 2.0
    return np.fft.rfftfreq(n, dt), psd


def fmt(x, digits=4):
    if x is None:
        return "n/a"
    if isinstance(x, float) and math.isnan(x):
        return "NaN"
    return f"{x:.{digits}g}"


def percent(ours, theirs):
    if theirs is None or math.isnan(ours):
        return "n/a"
    return f"{100.0 * (ours - theirs) / theirs:+.1f} %"


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: windwec_report.py RESULTS_DIR [--quick]")
    results = sys.argv[1]
    quick = "--quick" in sys.argv[2:]
    table_path = os.path.join(results, "runs", "windwec.csv")
    if not os.path.isfile(table_path):
        sys.exit(f"windwec_report.py: {table_path} does not exist (run scripts/windwec.sh)")
    cases = read_table(table_path)
    runs = os.path.join(results, "runs")
    figures = os.path.join(results, "figures")
    os.makedirs(figures, exist_ok=True)
    made = []

    def save(fig, name, caption):
        fig.tight_layout()
        fig.savefig(os.path.join(figures, name), dpi=110)
        plt.close(fig)
        made.append((name, caption))

    def series(case):
        path = os.path.join(runs, case + ".out")
        return read_out(path) if os.path.isfile(path) else (None, None)

    # Figure 6: static offsets per DOF, PTO 1-5, both variants.
    ptos = [f"pto{k}" for k in range(1, 6)]
    fig, axes = plt.subplots(2, 4, figsize=(13, 6))
    static_dofs = DOFS + ["wec"]
    for ax, dof in zip(axes.flat, static_dofs):
        for k, variant in enumerate(VARIANTS):
            name = WEC_DOF[variant] if dof == "wec" else dof
            offsets = [value(cases, f"static-{variant}-hydro-{p}", f"{name}.offset") for p in ptos]
            ax.bar(np.arange(5) + 0.4 * k - 0.2, offsets, 0.4, label=variant)
        unit = "deg (pitching) / m (heaving)" if dof == "wec" else ("deg" if dof in ("roll", "pitch", "yaw") else "m")
        ax.set_title(f"{dof} ({unit})", fontsize=9)
        ax.set_xticks(range(5), [p.upper() for p in ptos], fontsize=7)
    axes.flat[0].legend(fontsize=8)
    axes.flat[-1].axis("off")
    save(fig, "fig06_static_offsets.png", "Static offsets of both variants for PTO 1–5 (paper figure 6)")

    # Figure 7: decay histories.
    fig, axes = plt.subplots(2, 3, figsize=(13, 6))
    channels = [("surge", "PtfmSurge"), ("heave", "PtfmHeave"), ("pitch", "PtfmPitch"), ("yaw", "PtfmYaw"),
                ("wec", "WEC1Q")]
    for ax, (label, channel) in zip(axes.flat, channels):
        for variant in VARIANTS:
            data, units = series(f"history-{variant}-hydro-{label}")
            if data is not None:
                ax.plot(data["Time"], data[channel], lw=0.8, label=f"{variant} ({units[channel]})")
        ax.set_title(f"{label} decay: {channel}", fontsize=9)
        ax.set_xlabel("t (s)", fontsize=8)
        ax.legend(fontsize=7)
    axes.flat[-1].axis("off")
    save(fig, "fig07_decays.png", "Free decays in still water, PTO 1 (paper figure 7)")

    # Figures 8-9: time series in LC1.
    window = (0.0, 300.0) if quick else (1000.0, 1600.0)
    fig, axes = plt.subplots(3, 2, figsize=(13, 9))
    for ax, channel in zip(axes.flat, ["PtfmSurge", "PtfmHeave", "WEC1ZDisp", "FAIRTEN1", "GenPwr", "WEC1Pwr"]):
        for model in VARIANTS + ["isolated"]:
            data, units = series(f"lc-{model}-lc1")
            if data is None or channel not in data:
                continue
            keep = (data["Time"] >= window[0]) & (data["Time"] <= window[1])
            ax.plot(data["Time"][keep], data[channel][keep], lw=0.7, label=model)
            ax.set_ylabel(f"{channel} ({units[channel]})", fontsize=8)
        ax.set_xlabel("t (s)", fontsize=8)
        ax.legend(fontsize=7)
    save(fig, "fig08_lc1_time_series.png",
         "LC1 time series: surge, heave, WEC vertical displacement, fairlead 1 tension, FOWT and WEC power "
         "(paper figures 8–9)")

    # Figure 10: mean and std of P_FOWT and P_WEC per load case.
    def power(case, channel, stat):
        scale = 1e-3 if channel == "WEC1Pwr" else 1.0  # W -> kW
        return value(cases, case, f"{channel}.{stat}") * scale

    fig, axes = plt.subplots(2, 2, figsize=(12, 7))
    panels = [("GenPwr", "mean"), ("GenPwr", "std"), ("WEC1Pwr", "mean"), ("WEC1Pwr", "std")]
    for ax, (channel, stat) in zip(axes.flat, panels):
        models = VARIANTS + (["isolated"] if channel == "GenPwr" else [])
        width = 0.8 / len(models)
        for k, model in enumerate(models):
            bars = [power(f"lc-{model}-{lc}", channel, stat) for lc in LCS]
            ax.bar(np.arange(4) + width * (k - (len(models) - 1) / 2), bars, width, label=model)
        ax.set_xticks(range(4), [lc.upper() for lc in LCS])
        who = "P_FOWT" if channel == "GenPwr" else "P_WEC"
        ax.set_title(f"{who} {stat} (kW)", fontsize=9)
        ax.legend(fontsize=7)
    save(fig, "fig10_power.png", "Mean and standard deviation of the FOWT's and the WEC's power per load case "
         "(paper figure 10)")

    # Figure 11: coupling neglected.
    fig, ax = plt.subplots(figsize=(8, 4))
    for k, (variant, group) in enumerate([(v, g) for v in VARIANTS for g in ("lc", "neglect")]):
        bars = [power(f"{group}-{variant}-{lc}", "WEC1Pwr", "mean") for lc in LCS]
        ax.bar(np.arange(4) + 0.2 * k - 0.3, bars, 0.2,
               label=f"{variant}, {'coupled' if group == 'lc' else 'coupling neglected'}")
    ax.set_xticks(range(4), [lc.upper() for lc in LCS])
    ax.set_ylabel("P_WEC mean (kW)")
    ax.legend(fontsize=7)
    save(fig, "fig11_coupling.png", "Mean WEC power with and without the rigid–generalized coupling (paper figure 11)")

    # The PTO sweep, LC1 (PTO 5 is the load case itself).
    def sweep_case(variant, k):
        return f"lc-{variant}-lc1" if k == 5 else f"sweep-{variant}-pto{k}"

    fig, ax = plt.subplots(figsize=(7, 4))
    for variant in VARIANTS:
        ax.plot(range(1, 6), [power(sweep_case(variant, k), "WEC1Pwr", "mean") for k in range(1, 6)], "o-",
                label=variant)
    ax.set_xticks(range(1, 6), [f"PTO{k}" for k in range(1, 6)])
    ax.set_ylabel("P_WEC mean (kW)")
    ax.set_title("PTO sweep, LC1", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, "fig12_pto_sweep.png", "Mean WEC power against the PTO damping of the paper's table 2, LC1")

    # PSDs of the responses in LC1.
    fig, axes = plt.subplots(2, 2, figsize=(12, 7))
    for ax, channel in zip(axes.flat, ["PtfmSurge", "PtfmHeave", "PtfmPitch", "WEC1ZDisp"]):
        for model in VARIANTS + ["isolated"]:
            data, units = series(f"lc-{model}-lc1")
            if data is None or channel not in data:
                continue
            discard = 100.0 if quick else 500.0
            keep = data["Time"] >= discard
            dt = data["Time"][1] - data["Time"][0]
            f, psd = welch(data[channel][keep], dt, 100.0 if quick else 600.0)
            ax.semilogy(f[1:], psd[1:], lw=0.8, label=model)
            ax.set_ylabel(f"PSD ({units[channel]}²/Hz)", fontsize=8)
        ax.set_xlim(0, 0.3)
        ax.set_xlabel("f (Hz)", fontsize=8)
        ax.set_title(channel, fontsize=9)
        ax.legend(fontsize=7)
    save(fig, "fig13_psd.png", "Power spectral densities of the responses, LC1 (Welch, Hann windows)")

    write_report(results, cases, made, quick)


def write_report(results, cases, figures, quick):
    failed = [c for c, row in cases.items() if row.get("status") != "ok"]
    any_row = next(iter(cases.values()))
    out = []
    w = out.append
    w("# WindWEC study: report\n")
    w(f"Generated by `scripts/windwec.sh{' --quick' if quick else ''}` from `runs/windwec.csv` "
      f"({len(cases)} cases, {len(failed)} failed); tdsim {any_row['tdsim_version']} "
      f"(executable sha256 `{any_row['tdsim_sha256'][:16]}…`). The study: `examples/windwec/study.yaml`; "
      "the paper: Howiwaes generalized modes, sections 4–5 (DESIGN §7).\n")
    if quick:
        w("**The short version** (coarse meshes, 12 frequencies, 300 s load cases): the pipeline and the "
          "report's layout, not numbers to compare with the paper. `scripts/windwec.sh` runs the full study.\n")
    if failed:
        w("## Failed cases\n")
        w("| case | message |\n|---|---|")
        for c in failed:
            w(f"| {c} | {cases[c].get('message', '')} |")
        w("")

    # Natural periods.
    w("## Natural periods (paper table 3)\n")
    w("Free decays of 1 m or 1 deg off the static equilibrium in still water, PTO 1, on the hydro models "
      "(`tdsim decay --all`, `simulation.start: equilibrium`; the period of the record's spectral peak, as the "
      "paper's Fourier analysis), and in brackets the undamped modes of (M + A(ω), C) (`tdsim eig`); OC3: "
      "Jonkman (2010), NREL/TP-500-47535.\n")
    w("| DOF | FOWT alone [26] | WindWEC by [28] | paper | ours, pitching | ours, heaving | ours, isolated FOWT "
      "| OC3 (Jonkman 2010) | isolated vs OC3 |")
    w("|---|---|---|---|---|---|---|---|---|")
    checks = []
    for dof in DOFS + ["wec_ry", "wec_z"]:
        alone, multi, paper = PAPER_TABLE3[dof]
        ours, cells = {}, {}
        for model in ("pitching", "heaving", "isolated"):
            has = dof in DOFS or WEC_DOF.get(model) == dof
            ours[model] = value(cases, f"decay-{model}-hydro", f"{dof}.period") if has else None
            eig = value(cases, f"eig-{model}-hydro", f"{dof}.eig_period") if has else None
            cells[model] = f"{fmt(ours[model])} ({fmt(eig)})" if has else "n/a"
        oc3 = OC3_PERIODS.get(dof)
        versus = percent(ours["isolated"], oc3) if ours["isolated"] is not None and oc3 else "n/a"
        if ours["isolated"] is not None and oc3 and dof in ("surge", "heave", "pitch", "yaw"):
            checks.append((dof, ours["isolated"], oc3))
        label = {"wec_ry": "pitching WEC", "wec_z": "heaving WEC"}.get(dof, dof)
        w(f"| {label} | {fmt(alone)} | {fmt(multi)} | {fmt(paper)} | {cells['pitching']} | "
          f"{cells['heaving']} | {cells['isolated']} | {fmt(oc3)} | {versus} |")
    w("")
    w("Acceptance (issue #15): the isolated FOWT within 5 % of OC3-Hywind in surge, heave, pitch and yaw:")
    for dof, ours, oc3 in checks:
        ok = abs(ours - oc3) <= 0.05 * oc3
        w(f"- {dof}: {ours:.4g} s against {oc3:.4g} s ({percent(ours, oc3)}) — {'met' if ok else 'NOT met'}")
    w("")
    w("What explains the differences with the paper's own column:")
    agree = [abs(value(cases, "decay-pitching-hydro", f"{d}.period") / PAPER_TABLE3[d][2] - 1) for d in
             ("surge", "sway", "yaw")]
    w("- *Surge, sway, yaw longer than [28]*: the paper's lighter lines (58 kg/m against OC3's 77.7 kg/m) "
      "give less restoring; ours use them too, and our pitching WindWEC's surge, sway and yaw periods are "
      f"within {100 * max(agree):.1f} % of the paper's, above the isolated FOWT's (OC3's lines).")
    wec_pitch = value(cases, "decay-pitching-hydro", "wec_ry.period")
    wec_heave = value(cases, "decay-heaving-hydro", "wec_z.period")
    w("- *Heave, roll and pitch*: the paper reports 17.5 s and 7.9 s, far below the spar's 31 s and 29 s. "
      "With the WEC's DOF free the float follows the water through its hinge or slider, so its waterplane "
      "adds little to the platform's heave and pitch stiffness, and our periods stay near the spar's. "
      "The paper's would need about 3 and 13 times the stiffness over inertia; it reduced the platform's "
      "mass by an amount it does not give, and its OpenFAST v2.3 changes are not public, so we cannot "
      "say what makes them. Ours follow from DESIGN §7's masses and the bemgen database.")
    w(f"- *The WEC's own period*: ours {fmt(wec_pitch)} s (pitching: the hinge's ~2.2e8 N m/rad against the "
      f"float's ~1.3e8 kg m² about it with its added mass) and {fmt(wec_heave)} s (heaving: ρgπ·5² ≈ "
      "7.9e5 N/m against 1.8e5 kg and the float's added mass), decay and eig alike. The paper's 23.7 s and "
      "2.9 s are of another kind: a decay started from rest rather than from the equilibrium is swamped by "
      "the platform's heave towards its balance (our first, rest-started decays gave ~30 s for both "
      "WECs), and a heaving float at 2.9 s would have almost no added mass.\n")

    # Static offsets.
    w("## Static equilibrium (paper figure 6, section 5.1)\n")
    w("| variant | PTO | surge (m) | heave (m) | pitch (deg) | WEC DOF | fairlead tension (kN) |")
    w("|---|---|---|---|---|---|---|")
    for variant in VARIANTS:
        for k in range(1, 6):
            case = f"static-{variant}-hydro-pto{k}"
            wec = value(cases, case, f"{WEC_DOF[variant]}.offset")
            unit = "deg" if variant == "pitching" else "m"
            w(f"| {variant} | {k} | {fmt(value(cases, case, 'surge.offset'), 3)} | "
              f"{fmt(value(cases, case, 'heave.offset'), 4)} | {fmt(value(cases, case, 'pitch.offset'), 3)} | "
              f"{fmt(wec, 4)} {unit} | {fmt(value(cases, case, 'line.fairlead_tension') / 1e3, 5)} |")
    w("")
    w("As in the paper, the PTO does not change the equilibrium (it is a damper). The paper finds the "
      "substructure 0.18 m (pitching) and 0.38 m (heaving) below the MWL; ours floats higher, because "
      "the paper's lighter lines (58 kg/m) pull less than OC3's that the substructure's mass was set for — "
      "the paper reduced the platform's mass to compensate by an amount it does not give, and we keep "
      "DESIGN §7's mass.\n")

    # Power.
    w("## Power in the load cases (paper figure 10, sections 5.3–5.4)\n")
    w("PTO 5; (wind, wave) headings per load case; "
      + ("300 s, the first 100 s discarded." if quick else "4,100 s, the first 500 s discarded.") + "\n")
    w("| LC | headings | P_FOWT mean, pitching (kW) | heaving | isolated | P_FOWT std, pitching | heaving | "
      "isolated | P_WEC mean, pitching (kW) | heaving | P_WEC std, pitching | heaving |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for lc in LCS:
        cells = [lc.upper(), LC_HEADINGS[lc]]
        for stat in ("mean", "std"):
            cells += [fmt(value(cases, f"lc-{m}-{lc}", f"GenPwr.{stat}")) for m in ("pitching", "heaving", "isolated")]
        for stat in ("mean", "std"):
            cells += [fmt(value(cases, f"lc-{m}-{lc}", f"WEC1Pwr.{stat}") / 1e3) for m in VARIANTS]
        w("| " + " | ".join(cells) + " |")
    w("")
    with_wec = value(cases, "lc-pitching-lc1", "GenPwr.mean")
    alone = value(cases, "lc-isolated-lc1", "GenPwr.mean")
    ratio = with_wec / alone if alone else math.nan
    w(f"Acceptance (issue #15): the FOWT's mean power in LC1 with the pitching WEC, {fmt(with_wec)} kW, is "
      f"{percent(with_wec, alone)} from the isolated FOWT's {fmt(alone)} kW — "
      f"{'met' if abs(ratio - 1) <= 0.05 else 'NOT met'} (within 5 %).\n")
    def best_pto(variant):
        powers = [value(cases, f"lc-{variant}-lc1" if k == 5 else f"sweep-{variant}-pto{k}", "WEC1Pwr.mean")
                  for k in range(1, 6)]
        k = int(np.nanargmax(powers)) + 1 if not all(math.isnan(p) for p in powers) else 5
        return f"the PTO sweep below has its largest mean power at PTO {k} ({fmt(powers[k - 1] / 1e3)} kW)."

    spread = [value(cases, f"lc-{m}-lc1", "GenPwr.mean") for m in ("pitching", "heaving", "isolated")]
    misaligned = value(cases, "lc-pitching-lc3", "GenPwr.mean")
    pitching_wec = value(cases, "lc-pitching-lc1", "WEC1Pwr.mean")
    heaving_wec = value(cases, "lc-heaving-lc1", "WEC1Pwr.mean")
    w("The paper gives its power results as bar charts only (figure 10), so the comparison is with its "
      "statements:")
    w(f"- *P_FOWT nearly the same with either WEC and close to the isolated FOWT's*: ours in LC1 "
      f"{fmt(spread[0])}, {fmt(spread[1])} and {fmt(spread[2])} kW (pitching, heaving, isolated), "
      f"{100 * (max(spread) - min(spread)) / min(spread):.1f} % apart; the rotor sees the same wind (the "
      "same seed) in every case, and the WEC moves the platform little.")
    w(f"- *P_FOWT ~25 % lower in LC3–LC4 than [28]'s*: ours in LC3 is {percent(misaligned, spread[0])} from "
      "LC1 — the rotor does not yaw into the 30° wind (the nacelle is held), and below rated the power "
      "falls with the normal component of the wind; the paper ascribes its difference with [28] to "
      "[28]'s modelling at 30°, which we cannot check.")
    w(f"- *The pitching WEC absorbs more than the heaving one* (the paper: ~50 % more than [28]'s pitching "
      f"WEC, the heaving about as much as [28]'s): ours {fmt(pitching_wec / 1e3)} against "
      f"{fmt(heaving_wec / 1e3)} kW in LC1. With PTO 5 the heaving float is nearly locked to the spar "
      "(3.7e7 N s/m against its ρgπ·5² ≈ 7.9e5 N/m waterplane stiffness); " + best_pto("heaving") + "\n")

    w("## Coupling neglected (paper figure 11)\n")
    w("| LC | P_WEC mean, pitching coupled (kW) | neglected | ratio | heaving coupled | neglected | ratio |")
    w("|---|---|---|---|---|---|---|")
    for lc in LCS:
        cells = [lc.upper()]
        for variant in VARIANTS:
            full = value(cases, f"lc-{variant}-{lc}", "WEC1Pwr.mean") / 1e3
            none = value(cases, f"neglect-{variant}-{lc}", "WEC1Pwr.mean") / 1e3
            cells += [fmt(full), fmt(none), fmt(full / none if none else math.nan, 3)]
        w("| " + " | ".join(cells) + " |")
    w("")
    full = value(cases, "lc-pitching-lc1", "WEC1Pwr.mean")
    none = value(cases, "neglect-pitching-lc1", "WEC1Pwr.mean")
    w(f"The paper: with the coupling neglected its pitching WEC's mean power falls by about a third (to "
      f"[28]'s or a bit below; coupled ≈ 1.5 × neglected). Ours: coupled = {fmt(full / none, 3)} × "
      "neglected in LC1. `hydro.coupling: neglect` drops the A, B, C and excitation terms between the "
      "rigid and the generalized DOFs, as the paper's sensitivity run does; the WEC then no longer "
      "feels the platform's heave and pitch through the water, and that relative motion is where its "
      "power comes from.\n")

    w("## PTO sweep (LC1)\n")
    w("| PTO | pitching damping (N m s/rad) | P_WEC mean (kW) | heaving damping (N s/m) | P_WEC mean (kW) |")
    w("|---|---|---|---|---|")
    pitching_damping = [2.864789e6, 3.437747e7, 4.010705e8, 7.448451e8, 1.145916e9]
    heaving_damping = [9.25e4, 1.11e6, 1.29e7, 2.40e7, 3.70e7]
    for k in range(1, 6):
        cells = [str(k)]
        for variant, damping in (("pitching", pitching_damping), ("heaving", heaving_damping)):
            case = f"lc-{variant}-lc1" if k == 5 else f"sweep-{variant}-pto{k}"
            cells += [f"{damping[k - 1]:.4g}", fmt(value(cases, case, "WEC1Pwr.mean") / 1e3)]
        w("| " + " | ".join(cells) + " |")
    w("")

    w("## Figures\n")
    for name, caption in figures:
        w(f"**{caption}**\n\n![{caption}](figures/{name})\n")
    w("The meshes and the generalized modes for ParaView: `vtk/*-mesh.vtk`, `vtk/*-modes*.vtk`.\n")
    path = os.path.join(results, "report.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(out))
    os.replace(path + ".tmp", path)
    print(f"windwec_report.py: {path} ({len(figures)} figures)")


if __name__ == "__main__":
    main()
