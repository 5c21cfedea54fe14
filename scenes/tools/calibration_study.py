#!/usr/bin/env python3
"""The calibration study of what the paper leaves unstated (README, "Calibration").

For every variant of the grid below it writes the four flow scenes (make_paper_scenes.py --out), runs
`debrisbox sweep VARIANT/deposition.json --seeds N` and the same for wall_impact.json (each seed a different
compacted assembly; the debris flow to 6.5 s is made once per variant and seed and shared through the cache),
then gathers every run's headline numbers into
    DIR/study.csv      one row per variant: its parameters, then mean and sample standard deviation over the
                       seeds of the deposit's length (full, and of the middle 95 % of its area), the disks still
                       behind the plain, its thickness, the share of runs settled by 18 s, the mean
                       speed at 18 s, the dam's first impact, and the runs that failed;
    DIR/plots/*.png    the deposit's length and the impact time over the swept plane (gnuplot; the .gp beside
                       each holds its data).
Long (about 30 min on two cores for the default grid and 4 seeds): not part of the test suite.

    python3 scenes/tools/calibration_study.py [--program build/debrisbox] [--seeds 4] [--jobs 2] [-o out/calibration]
"""
import argparse
import csv
import itertools
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_paper_scenes as paper  # noqa: E402

# The plane: rolling resistance (particle-particle and particle-wall alike) x the bed's friction x global
# damping (eq. 1's Ci per particle, Di = Ci / 10 m^2 as in the compaction's 5000 / 500), with Table 1's bumps;
# then the bumps alone under Table 1's law.
ROLLING = [0.0, 0.1, 0.3]
WALL_MU = [0.1, 0.5]
DAMPING = [0.0, 100.0, 300.0]
BUMPS = [(0.0, 60.0), (4.5, 60.0), (3.0, 30.0)]
# Evidence, not candidates: the grains' own friction raised above Table 1's 0.1 (with mu_r 0.1, bed mu 0.5).
GRAIN_MU = [0.3, 0.5]

QUANTITIES = [  # (study.csv name, scene, sweep.csv column)
    ("deposit_length_m", "deposition", "analysis.deposit.length_m"),
    ("deposit_central_length_m", "deposition", "analysis.deposit.central_length_m"),
    ("behind_plain", "deposition", "analysis.deposit.behind_plain"),
    ("deposit_thickness_m", "deposition", "analysis.deposit.max_thickness_m"),
    ("deposit_settled", "deposition", "analysis.deposit.settled"),
    ("mean_speed_18s_m_per_s", "deposition", "final.mean_speed"),
    ("impact_time_s", "wall_impact", "walls.dam.impact_time"),
    ("peak_force_N_per_m", "wall_impact", "walls.dam.peak_normal_force_N_per_m"),
]


def variants():
    for ci, mu_r, mu_w in itertools.product(DAMPING, ROLLING, WALL_MU):
        yield dict(paper.TABLE1, rolling_resistance=mu_r, wall_mu=mu_w, damping=[ci, ci / 10.0] if ci else None)
    for h, spacing in BUMPS:
        yield dict(paper.TABLE1, bump_height=h, bump_spacing=spacing)
    for mu in GRAIN_MU:
        yield dict(paper.TABLE1, rolling_resistance=0.1, wall_mu=0.5, grain_mu=mu)


def tag(v):
    ci = v["damping"][0] if v["damping"] else 0.0
    grain = f"_g{v['grain_mu']:g}" if v["grain_mu"] != paper.TABLE1["grain_mu"] else ""
    return f"r{v['rolling_resistance']:g}_w{v['wall_mu']:g}_c{ci:g}_b{v['bump_height']:g}x{v['bump_spacing']:g}{grain}"


def run_sweep(program, scene, out, seeds, jobs):
    if os.path.exists(os.path.join(out, "sweep.csv")):
        return  # done by an earlier call: the study resumes where it stopped
    cmd = [program, "sweep", scene, "--seeds", str(seeds), "--jobs", str(jobs), "-o", out, "--no-render"]
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=False)  # exit 1 when some runs failed: their rows say why


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def mean_sd(values):
    """Mean, sample standard deviation and count of the finite numbers among `values` (None, None, 0 if none)."""
    xs = [x for x in values if x is not None and math.isfinite(x)]
    if not xs:
        return None, None, 0
    mean = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - mean) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return mean, sd, len(xs)


def stats(values):
    mean, sd, n = mean_sd(x for x in (float(v) for v in values if v not in ("", None)) if not math.isnan(x))
    return (f"{mean:.6g}", f"{sd:.6g}") if n else ("", "")


def sweep_arguments(description, seeds, out):
    """The options both study scripts take: the program, the seeds per point, the jobs, the output folder."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--program", default="build/debrisbox")
    ap.add_argument("--seeds", type=int, default=seeds)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("-o", "--out", default=out)
    return ap


def main():
    a = sweep_arguments(__doc__, 4, "out/calibration").parse_args()
    program = os.path.abspath(a.program)
    rows = []
    for v in variants():
        t = tag(v)
        scenes = os.path.join(a.out, "scenes", t)
        paper.write_variant(v, scenes)
        row = {"variant": t, "rolling_resistance": v["rolling_resistance"], "wall_mu": v["wall_mu"],
               "damping_Ci": v["damping"][0] if v["damping"] else 0.0, "bump_height_m": v["bump_height"],
               "bump_spacing_m": v["bump_spacing"], "grain_mu": v["grain_mu"]}
        failed = 0
        for scene in ("deposition", "wall_impact"):
            out = os.path.join(a.out, "runs", t, scene)
            run_sweep(program, os.path.join(scenes, scene + ".json"), out, a.seeds, a.jobs)
            runs = read_rows(os.path.join(out, "sweep.csv"))
            failed += sum(1 for r in runs if r["exit_status"] != "0")
            ok = [r for r in runs if r["exit_status"] == "0"]
            for name, s, column in QUANTITIES:
                if s == scene:
                    # A dam never reached by 15 s has impact_time -1: counted apart, not averaged.
                    values = [r.get(column, "") for r in ok if not (name == "impact_time_s" and float(r[column]) < 0)]
                    row[name], row[name + "_sd"] = stats(values)
            if scene == "wall_impact":
                row["no_impact_runs"] = sum(1 for r in ok if float(r["walls.dam.impact_time"]) < 0)
        row["failed_runs"] = failed
        rows.append(row)
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "study.csv")
    with open(path + ".tmp", "w", newline="") as f:
        f.write(f"# calibration study: {a.seeds} seeds per variant, {program}\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)
    print(path)
    plot(rows, os.path.join(a.out, "plots"), a.seeds)


def plot(rows, folder, seeds):
    """Deposit length and impact time against global damping, one curve per (rolling resistance, bed mu)."""
    os.makedirs(folder, exist_ok=True)
    plane = [r for r in rows if (r["bump_height_m"], r["bump_spacing_m"], r["grain_mu"]) ==
             (paper.TABLE1["bump_height"], paper.TABLE1["bump_spacing"], paper.TABLE1["grain_mu"])]
    for name, label, paper_value in (("deposit_central_length_m", "deposit length at 18 s, middle 95 % (m)", 86.8),
                                     ("impact_time_s", "first impact on the dam (s)", 7.0)):
        gp = [f"set terminal pngcairo size 800,520 font ',11'", f"set output '{name}.png'",
              "set xlabel 'global damping Ci per particle (N s/m; Di = Ci / 10 m^2)'", f"set ylabel '{label}'",
              "set key outside right", "set grid", f"set title 'calibration study ({seeds} seeds per point): mean ± seed spread" +
              ("; runs without an impact by 15 s left out" if name == "impact_time_s" else "") + "'"]
        blocks, plots = [], []
        for k, (mu_r, mu_w) in enumerate(itertools.product(ROLLING, WALL_MU)):
            pts = [r for r in plane if r["rolling_resistance"] == mu_r and r["wall_mu"] == mu_w and r[name] != ""]
            blocks.append(f"$d{k} << EOD\n" + "".join(f"{r['damping_Ci']} {r[name]} {r[name + '_sd']}\n" for r in pts) + "EOD")
            plots.append(f"$d{k} using 1:2:3 with yerrorlines title 'mu_r {mu_r:g}, bed mu {mu_w:g}'")
        plots.append(f"{paper_value} with lines dashtype 2 lc 'black' title 'paper'")
        text = "\n".join(blocks + gp) + "\nplot " + ", \\\n     ".join(plots) + "\n"
        with open(os.path.join(folder, name + ".gp"), "w") as f:
            f.write(text)
        subprocess.run(["gnuplot", name + ".gp"], cwd=folder, check=False)


if __name__ == "__main__":
    main()
