#!/usr/bin/env python3
"""tools/dev bench's last step: one JSON of the run's results and PNG charts, from what
tools/run-benchmarks wrote (Google Benchmark JSON and the demo's frame reports).

    bench_report.py RESULTS_DIR [--publish REPO_ROOT]

Writes RESULTS_DIR/results.json, RESULTS_DIR/chart-lights.png (frame time against light count,
forward, deferred volumes and deferred tiled), RESULTS_DIR/chart-frontend.png (frontend ns per
renderable against the renderable count, with the memcpy line) and RESULTS_DIR/chart-passes.png
(per-pass GPU time of the demo, peer and manylights scenes, before issue 15 and after). --publish also copies the charts to
assets/screenshots/ and rewrites README.md between its 'bench:begin' and 'bench:end' markers with
tables made from results.json, so the README's numbers are this run's, never typed by hand.
"""
import argparse
import datetime
import json
import pathlib
import platform
import re
import shutil
import sys

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402

LIGHT_COUNTS = (1, 8, 32, 128, 1024)
LIGHT_MODES = {"forward": "forward", "deferred": "deferred, light volumes", "tiled": "deferred, tiled"}
PASS_SCENES = ("demo", "peer", "manylights")
FRONTEND_SERIES = {
    "FrontendDeferred": "deferred, instancing on",
    "FrontendDeferredUnity": "deferred, Unity batching",
    "FrontendForward": "forward",
    "MemcpyComponents": "memcpy of the component bytes",
}


def fail(message):
    print(f"bench_report: {message}", file=sys.stderr)
    sys.exit(2)


def read_json(path):
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as error:
        fail(f"{path}: {error}")


def google_benchmark(path):
    """name -> the benchmark's entry: the median of its repetitions where the run repeated it
    (tools/run-benchmarks asks for 3), else its one run."""
    if not path.exists():
        return {}
    entries = read_json(path).get("benchmarks", [])
    medians = {e["run_name"]: e for e in entries if e.get("aggregate_name") == "median"}
    if medians:
        return medians
    return {e["name"]: e for e in entries if e.get("run_type", "iteration") == "iteration"}


def frame_ms(report_path):
    report = read_json(report_path)
    return report["timings"]["frameMsMedian"], report


def before_after_paths(results_dir, name):
    """tools/before-after's reports: per scene and path, each build's median round and the ratio."""
    found = {}
    for path in sorted(results_dir.glob(f"{name}-*-*-*-[0-9].json")):
        match = re.fullmatch(rf"{name}-(before|after)-(.+)-(forward|deferred)-[0-9]\.json", path.name)
        if match:
            ms, report = frame_ms(path)
            by_pass = {n: t for n, t in report["timings"].get("byPass", {}).items() if n != "capture"}
            found.setdefault(f"{match[2]}, {match[3]}", {}).setdefault(match[1], []).append((ms, by_pass))
    table = {}
    for case, builds in found.items():
        entry = {}
        for build, rounds in builds.items():
            ms, by_pass = sorted(rounds, key=lambda r: r[0])[len(rounds) // 2]
            entry[build] = {"ms": ms, "byPass": by_pass, "rounds": [r[0] for r in rounds]}
        if "before" in entry and "after" in entry:
            entry["ratio"] = entry["after"]["ms"] / entry["before"]["ms"]
        table[case] = entry
    return table


def yardstick(results_dir):
    """The floor passes' GPU ms (tools/run-benchmarks' yardstick-PASS-ROUND.json): each pass's
    median over the rounds. F is 'yardstick: fill'."""
    times = {}
    for path in sorted(results_dir.glob("yardstick-[0-9]-[0-9].json")):
        for name, ms in read_json(path)["timings"].get("byPass", {}).items():
            if name.startswith("yardstick: "):
                times.setdefault(name[len("yardstick: "):], []).append(ms)
    return {name: sorted(v)[len(v) // 2] for name, v in times.items()}


def issue26(results_dir):
    """tools/run-benchmarks' issue 26 runs (i26-VARIANT-CASE-ROUND.json): per case, each variant's
    median round (frame ms, resident MiB after the run, peak resident MiB) and the deferred layouts
    against forward. The tier-3 Shadows case (i26-tier3-shadows-ROUND.json) is there for its memory."""
    found = {}
    for path in sorted(results_dir.glob("i26-*-*-[0-9].json")):
        match = re.fullmatch(r"i26-(forward|fused|unity|tier3)-(.+)-[0-9]\.json", path.name)
        if match:
            ms, report = frame_ms(path)
            memory = report.get("memory", {})
            resident = memory.get("residentBytes", 0) / 2**20
            peak = memory.get("peakResidentBytes", memory.get("residentBytes", 0)) / 2**20
            found.setdefault(match[2], {}).setdefault(match[1], []).append((ms, resident, peak))
    table = {}
    for case, variants in found.items():
        entry = {variant: sorted(rounds)[len(rounds) // 2] for variant, rounds in variants.items()}
        if "forward" in entry:
            for variant in ("fused", "unity"):
                if variant in entry:
                    entry[variant + "/forward"] = entry[variant][0] / entry["forward"][0]
        table[case] = entry
    return table


def collect(results_dir):
    results = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": platform.node(),
    }
    frontend = google_benchmark(results_dir / "frontend_bench.json")
    series = {}
    for name, label in FRONTEND_SERIES.items():
        points = []
        for key, entry in frontend.items():
            match = re.fullmatch(rf"{name}/(\d+)", key)
            if match and "per_renderable" in entry:
                points.append({"renderables": int(match.group(1)), "ns": entry["per_renderable"] * 1e9})
        series[name] = {"label": label, "points": sorted(points, key=lambda p: p["renderables"])}
    results["frontend"] = series

    lights = {mode: [] for mode in LIGHT_MODES}
    for count in LIGHT_COUNTS:
        for path in LIGHT_MODES:
            report_path = results_dir / f"manylights-{count}-{path}.json"
            if report_path.exists():
                ms, report = frame_ms(report_path)
                lights[path].append({"lights": count, "ms": ms, "device": report["device"]})
    results["manylights"] = lights
    # Per extra light: the least-squares slope over 1..32 lights, each path, and their ratio.
    slopes = {}
    def slope(points, most):
        xs = [p["lights"] for p in points if p["lights"] <= most]
        ys = [p["ms"] for p in points if p["lights"] <= most]
        if len(xs) < 2:
            return None
        mean_x, mean_y = sum(xs) / len(xs), sum(ys) / len(ys)
        return sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys)) / sum((x - mean_x) ** 2 for x in xs)

    for path in ("forward", "deferred"):
        if slope(lights[path], 32) is not None:
            slopes[path] = slope(lights[path], 32)
    if len(slopes) == 2 and slopes["forward"] > 0:
        results["perLightMs"] = {**slopes, "ratio": slopes["deferred"] / slopes["forward"]}
    # Issue 15: every mode's cost per added light over 1..128 lights (forward's last point), and
    # tiled's 1024-light frame against its 1-light frame.
    wide = {mode: slope(lights[mode], 128) for mode in LIGHT_MODES}
    if all(v is not None for v in wide.values()) and wide["forward"] > 0:
        tiled = {p["lights"]: p["ms"] for p in lights["tiled"]}
        deferred = {p["lights"]: p["ms"] for p in lights["deferred"]}
        forward = {p["lights"]: p["ms"] for p in lights["forward"]}
        results["perLightMs128"] = {**wide, "tiledRatio": wide["tiled"] / wide["forward"],
                                    "volumesRatio": wide["deferred"] / wide["forward"]}
        if 1 in tiled and 1024 in tiled:
            results["tiled1024"] = {"oneMs": tiled[1], "manyMs": tiled[1024], "ratio": tiled[1024] / tiled[1]}
        if 32 in deferred and 32 in forward:
            results["volumes32"] = {"deferredMs": deferred[32], "forwardMs": forward[32],
                                    "ratio": deferred[32] / forward[32]}

    # Issue 15: the same scenes before it (a commit built beside) and after, in the same run.
    # Three alternating rounds each (tools/run-benchmarks): the round with the median frame time.
    before_after = {}
    for scene in ("peer", "empty", "demo", "manylights", "peer-window"):
        entry = {}
        for build in ("before", "after"):
            rounds = sorted((frame_ms(path) for path in results_dir.glob(f"i15-{build}-{scene}-[0-9].json")),
                            key=lambda r: r[0])
            if rounds:
                ms, report = rounds[len(rounds) // 2]
                by_pass = {name: t for name, t in report["timings"].get("byPass", {}).items() if name != "capture"}
                entry[build] = {"ms": ms, "gpuMs": report["timings"].get("gpuFrameMs"), "byPass": by_pass,
                                "rounds": [r[0] for r in rounds]}
        if "before" in entry and "after" in entry:
            entry["ratio"] = entry["after"]["ms"] / entry["before"]["ms"]
        if entry:
            before_after[scene] = entry
    results["issue15"] = before_after
    results["issue25"] = before_after_paths(results_dir, "i25")
    results["yardstick"] = yardstick(results_dir)
    results["issue26"] = issue26(results_dir)

    scenes = {}
    for name, file in (("demo, deferred LDR", "demo-hdr-off.json"), ("demo, deferred HDR", "demo-hdr-on.json"),
                       ("peer, deferred", "peer.json")):
        if (results_dir / file).exists():
            ms, report = frame_ms(results_dir / file)
            scenes[name] = {"ms": ms, "cpuMs": report["timings"]["cpuFrameMs"], "drawCalls": report["drawCalls"]["total"],
                            "width": report["width"], "height": report["height"]}
    results["scenes"] = scenes

    # Shadows (issue 13): the Shadows scene with and without its shadows, both paths; and the
    # static spot scene's depth-view GPU time on its first frame against its cached frames.
    shadows = {}
    for mode in ("scene", "off"):
        for path in ("forward", "deferred"):
            report_path = results_dir / f"shadows-{mode}-{path}.json"
            if report_path.exists():
                shadows[f"{path} {'with' if mode == 'scene' else 'without'}"] = frame_ms(report_path)[0]
    results["shadows"] = shadows

    def depth_view_ms(report_path):
        if not report_path.exists():
            return None
        by_pass = read_json(report_path)["timings"]["byPass"]
        return sum(ms for name, ms in by_pass.items() if name.startswith("depth view"))

    first, cached = depth_view_ms(results_dir / "spot-cache-1.json"), depth_view_ms(results_dir / "spot-cache-10.json")
    if first and cached is not None:
        results["shadowCache"] = {"firstMs": first, "cachedMs": cached, "ratio": cached / first}

    # Reflection probes (issue 14): the reflections pass's share of the Reflections scene's deferred
    # GPU frame (the screenshot's readback left out of the frame), and one probe's capture and
    # prefilter on demand against a frame of the one-probe scene (both wall time).
    if (results_dir / "reflections.json").exists():
        by_pass = read_json(results_dir / "reflections.json")["timings"]["byPass"]
        frame = sum(ms for name, ms in by_pass.items() if name != "capture")
        results["reflections"] = {"passMs": by_pass.get("reflections", 0.0), "frameMs": frame,
                                  "share": by_pass.get("reflections", 0.0) / frame}
    if (results_dir / "probe-capture.json").exists():
        ms, report = frame_ms(results_dir / "probe-capture.json")
        on_demand = [u for u in report.get("probeUpdates", []) if u["frame"] > 0]
        if on_demand:
            results["probeCapture"] = {"captureMs": on_demand[0]["ms"], "frameMs": ms,
                                       "ratio": on_demand[0]["ms"] / ms}

    other = {}
    ecs = google_benchmark(results_dir / "ecs_bench.json")
    for name in ("ViewEach", "PlainVectors"):
        if name in ecs and "per_entity" in ecs[name]:
            other[f"ecs {name} ns/entity"] = ecs[name]["per_entity"] * 1e9
    sort = google_benchmark(results_dir / "sort_bench.json")
    for name in ("RadixSortRealistic", "StdSortRandom"):
        if name in sort and "per_item" in sort[name]:
            other[f"sort {name} ns/item"] = sort[name]["per_item"] * 1e9
    results["other"] = other
    return results


def chart_lights(results, out):
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    for path, style in (("forward", "o-"), ("deferred", "s-"), ("tiled", "^-")):
        points = results["manylights"].get(path, [])
        if points:
            ax.plot([p["lights"] for p in points], [p["ms"] for p in points], style, label=LIGHT_MODES[path])
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks(LIGHT_COUNTS, [str(c) for c in LIGHT_COUNTS])
    ax.set_xlabel("point lights (manylights, 1280x720, LDR)")
    ax.set_ylabel("frame time (ms)")
    ax.set_title("Frame time against light count")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def chart_passes(results, out):
    """Per scene two stacked bars, before and after issue 15: each graph pass's GPU ms."""
    rows = [(scene, build) for scene in PASS_SCENES for build in ("before", "after")
            if build in results.get("issue15", {}).get(scene, {})]
    fig, ax = plt.subplots(figsize=(8.4, 3.6), dpi=100)
    if rows:
        names = []
        for scene, build in rows:
            for name in results["issue15"][scene][build]["byPass"]:
                if name not in names:
                    names.append(name)
        colours = plt.get_cmap("tab20")
        for n, name in enumerate(names):
            widths = [results["issue15"][scene][build]["byPass"].get(name, 0.0) for scene, build in rows]
            lefts = [sum(results["issue15"][scene][build]["byPass"].get(m, 0.0) for m in names[:n])
                     for scene, build in rows]
            ax.barh(range(len(rows)), widths, left=lefts, color=colours(n % 20), label=name)
        ax.set_yticks(range(len(rows)), [f"{scene} {build}" for scene, build in rows])
        ax.invert_yaxis()
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    ax.set_xlabel("GPU ms per frame, by pass (deferred, 1280x720, headless, lavapipe)")
    ax.set_title("Where the time goes, before issue 15 and after")
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def chart_frontend(results, out):
    fig, ax = plt.subplots(figsize=(8.4, 3.6), dpi=100)
    for name, series in results["frontend"].items():
        points = series["points"]
        if points:
            style = "k--" if name == "MemcpyComponents" else "o-"
            ax.plot([p["renderables"] for p in points], [p["ns"] for p in points], style, label=series["label"])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("renderables (64 point lights)")
    ax.set_ylabel("ns per renderable")
    ax.set_title("CPU frontend cost per renderable")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def markdown(results):
    lines = [f"Results of one `tools/dev bench` run ({results['date']}), written by `tools/bench_report.py`.", ""]
    frontend = results["frontend"]
    counts = sorted({p["renderables"] for s in frontend.values() for p in s["points"]})
    if counts:
        lines += ["CPU frontend per renderable (pinned to one core, median of 3, 64 point lights):", "",
                  "| renderables | " + " | ".join(s["label"] for s in frontend.values()) + " |",
                  "|---" * (len(frontend) + 1) + "|"]
        for count in counts:
            cells = []
            for series in frontend.values():
                match = [p["ns"] for p in series["points"] if p["renderables"] == count]
                cells.append(f"{match[0]:.1f} ns" if match else "-")
            lines.append(f"| {count:,} | " + " | ".join(cells) + " |")
        deferred = {p["renderables"]: p["ns"] for p in frontend["FrontendDeferred"]["points"]}
        memcpy = {p["renderables"]: p["ns"] for p in frontend["MemcpyComponents"]["points"]}
        if 100000 in deferred and 100000 in memcpy:
            lines += ["", f"At 100k renderables the frontend takes {deferred[100000] / memcpy[100000]:.2f}x "
                          "the memcpy of the same component bytes."]
        lines += ["", "![frontend cost per renderable](assets/screenshots/chart-frontend.png)", ""]
    lights = results["manylights"]
    if any(lights.values()):
        lines += ["Deferred against forward (`manylights`, 1280x720, LDR, forward lights every light per pixel; "
                  "forward up to 128 lights):", "",
                  "| point lights | forward | deferred, volumes | deferred, tiled | volumes / forward |",
                  "|---|---|---|---|---|"]
        by_count = {}
        for path in LIGHT_MODES:
            for p in lights[path]:
                by_count.setdefault(p["lights"], {})[path] = p["ms"]

        def cell(value):
            return f"{value:.1f} ms" if value else "-"

        for count in sorted(by_count):
            f, d, t = (by_count[count].get(mode) for mode in LIGHT_MODES)
            ratio = f"{d / f:.2f}" if f and d else "-"
            lines.append(f"| {count} | {cell(f)} | {cell(d)} | {cell(t)} | {ratio} |")
        if "perLightMs" in results:
            per = results["perLightMs"]
            lines += ["", f"Per extra light (least squares over 1 to 32 lights): deferred {per['deferred']:.2f} ms, "
                          f"forward {per['forward']:.2f} ms: {per['ratio']:.3f}x."]
        if "perLightMs128" in results:
            per = results["perLightMs128"]
            lines += ["", f"Per added light over 1 to 128 lights: forward {per['forward']:.2f} ms, volumes "
                          f"{per['deferred']:.2f} ms ({per['volumesRatio']:.3f}x), tiled {per['tiled']:.2f} ms "
                          f"({per['tiledRatio']:.3f}x forward's)."]
        if "tiled1024" in results:
            t = results["tiled1024"]
            lines += [f"Tiled with 1024 lights: {t['manyMs']:.1f} ms, {t['ratio']:.2f}x its 1-light frame "
                      f"({t['oneMs']:.1f} ms)."]
        lines += ["", "![frame time against light count](assets/screenshots/chart-lights.png)", ""]
    issue15 = results.get("issue15", {})
    if issue15:
        lines += ["Before issue 15 (its first commit, built beside) and after, same run, 1280x720, deferred, "
                  "validation off (frame: median wall time; the median of three alternating rounds, all three "
                  "in brackets):", "", "| scene | before | after | after / before |", "|---|---|---|---|"]
        for scene, entry in issue15.items():
            if "ratio" in entry:
                label = "peer, in a window (Xvfb)" if scene == "peer-window" else f"{scene}, headless"
                rounds = {b: ", ".join(f"{ms:.0f}" for ms in entry[b]["rounds"]) for b in ("before", "after")}
                lines.append(f"| {label} | {entry['before']['ms']:.1f} ms ({rounds['before']}) | "
                             f"{entry['after']['ms']:.1f} ms ({rounds['after']}) | {entry['ratio']:.2f}x |")
        lines += ["", "GPU ms per pass (the frames' median of each pass's timestamps):", "",
                  "| scene | pass | before | after |", "|---|---|---|---|"]
        for scene in PASS_SCENES:
            entry = issue15.get(scene, {})
            if "before" not in entry or "after" not in entry:
                continue
            names = list(dict.fromkeys([*entry["before"]["byPass"], *entry["after"]["byPass"]]))
            for name in names:
                b, a = entry["before"]["byPass"].get(name), entry["after"]["byPass"].get(name)
                lines.append(f"| {scene} | {name} | {f'{b:.1f}' if b is not None else '-'} | "
                             f"{f'{a:.1f}' if a is not None else '-'} |")
        lines += ["", "![per-pass GPU time before and after](assets/screenshots/chart-passes.png)", ""]
    issue25 = {case: entry for case, entry in results.get("issue25", {}).items() if "ratio" in entry}
    if issue25:
        lines += ["Before issue 25 (f6134c9, built beside) and after, same run, 1280x720, LDR, validation off "
                  "(frame: median wall time; the median of three alternating rounds, all three in brackets):", "",
                  "| scene, path | before | after | after / before |", "|---|---|---|---|"]
        for case, entry in issue25.items():
            rounds = {b: ", ".join(f"{ms:.0f}" for ms in entry[b]["rounds"]) for b in ("before", "after")}
            lines.append(f"| {case} | {entry['before']['ms']:.1f} ms ({rounds['before']}) | "
                         f"{entry['after']['ms']:.1f} ms ({rounds['after']}) | {entry['ratio']:.2f}x |")
        lines.append("")
    issue26_cases = results.get("issue26", {})
    if issue26_cases:
        lines += ["Issue 26, tier 2, 1280x720, LDR, validation off (frame: median wall time of three alternating "
                  "rounds; deferred in the tier's fused layout and in Unity's):", "",
                  "| case | forward | deferred, fused | deferred, Unity's layout | fused / forward | Unity's / forward |"
                  " resident (fused): after the run, peak |", "|---|---|---|---|---|---|---|"]
        for case, e in issue26_cases.items():
            if "tier3" in e:
                t = e["tier3"]
                lines.append(f"| {case}, tier 3 (deferred HDR) | - | {t[0]:.1f} ms | - | - | - | "
                             f"{t[1]:.0f} MiB, {t[2]:.0f} MiB ({t[2] * 2**20 / 1e6:.0f} MB) |")
                continue
            cell = lambda v: f"{e[v][0]:.1f} ms" if v in e else "-"
            ratio = lambda v: f"{e[v + '/forward']:.2f}x" if v + "/forward" in e else "-"
            resident = (f"{e['fused'][1]:.0f} MiB, {e['fused'][2]:.0f} MiB ({e['fused'][2] * 2**20 / 1e6:.0f} MB)"
                        if "fused" in e else "-")
            lines.append(f"| {case} | {cell('forward')} | {cell('fused')} | {cell('unity')} | {ratio('fused')} | "
                         f"{ratio('unity')} | {resident} |")
        on, off = issue26_cases.get("shadows-on", {}), issue26_cases.get("shadows-off", {})
        if all(v in on and v in off for v in ("forward", "fused")):
            lines += ["", f"Shadows on against off: deferred {on['fused'][0] / off['fused'][0]:.2f}x, "
                          f"forward {on['forward'][0] / off['forward'][0]:.2f}x."]
        lines.append("")
    floor = results.get("yardstick", {})
    if floor.get("fill"):
        f = floor["fill"]
        lines += [f"The yardstick, 1280x720 (GPU ms; F = a constant-colour full-screen pass into one RGBA8 target): "
                  f"F = {f:.2f} ms, a blended one {floor.get('blend', 0):.2f} ms ({floor.get('blend', 0) / f:.1f} F), "
                  f"a constant G-buffer fill (RT0..RT3) {floor.get('gbuffer fill', 0):.2f} ms "
                  f"({floor.get('gbuffer fill', 0) / f:.1f} F).", "",
                  "Each scene's passes in F (the median round of the issue 25 'after' runs above):", "",
                  "| scene, path | pass | GPU ms | in F |", "|---|---|---|---|"]
        for case, entry in results.get("issue25", {}).items():
            after = entry.get("after")
            if not after:
                continue
            for name, ms in after["byPass"].items():
                lines.append(f"| {case} | {name} | {ms:.1f} | {ms / f:.1f} |")
        lines.append("")
    if results["scenes"]:
        lines += ["| scene | frame (median) | CPU plan + record | draw calls |", "|---|---|---|---|"]
        for name, s in results["scenes"].items():
            lines.append(f"| {name}, {s['width']}x{s['height']}, headless | {s['ms']:.1f} ms | {s['cpuMs']:.3f} ms | "
                         f"{s['drawCalls']} |")
        lines.append("")
    shadows = results.get("shadows", {})
    if len(shadows) == 4:
        lines += ["Shadows (the Shadows scene, 1280x720, LDR, tier 3: four 2048 cascades a light, soft 5x5):", "",
                  "| | forward | deferred |", "|---|---|---|"]
        for kind in ("with", "without"):
            lines.append(f"| {kind} shadows | {shadows['forward ' + kind]:.1f} ms | {shadows['deferred ' + kind]:.1f} ms |")
        lines += ["", f"Deferred with shadows is {shadows['deferred with'] / shadows['forward with']:.2f}x forward with "
                      f"shadows and {shadows['deferred with'] / shadows['deferred without']:.2f}x deferred without.", ""]
    if "shadowCache" in results:
        c = results["shadowCache"]
        lines += [f"Cached spot maps (spotlights, every light shadowed): the depth views take {c['firstMs']:.1f} ms "
                  f"on the first frame and {c['cachedMs']:.2f} ms on a cached one ({100 * c['ratio']:.1f}%).", ""]
    if "reflections" in results:
        r = results["reflections"]
        lines += [f"Deferred reflections (the Reflections scene, three probes, 1280x720): the reflections pass "
                  f"takes {r['passMs']:.1f} ms of a {r['frameMs']:.1f} ms GPU frame ({100 * r['share']:.0f}%; "
                  f"the composite into RT3 is part of the lighting pass).", ""]
    if "probeCapture" in results:
        c = results["probeCapture"]
        lines += [f"Capturing and prefiltering one 128x128 probe takes {c['captureMs']:.1f} ms, "
                  f"{c['ratio']:.2f}x a {c['frameMs']:.1f} ms deferred frame of the same scene at 1280x720.", ""]
    if results["other"]:
        lines += ["| other | number |", "|---|---|"]
        lines += [f"| {name} | {value:.2f} |" for name, value in results["other"].items()]
    return "\n".join(lines).rstrip() + "\n"


def publish(results_dir, root):
    shots = root / "assets" / "screenshots"
    shots.mkdir(parents=True, exist_ok=True)
    for chart in ("chart-lights.png", "chart-frontend.png", "chart-passes.png"):
        shutil.copyfile(results_dir / chart, shots / chart)
    readme = root / "README.md"
    text = readme.read_text()
    begin, end = "<!-- bench:begin -->", "<!-- bench:end -->"
    if begin not in text or end not in text:
        fail(f"{readme}: no {begin} ... {end} block to rewrite")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    readme.write_text(head + begin + "\n" + (results_dir / "results.md").read_text() + end + tail)
    print(f"bench_report: rewrote {readme}'s tables and {shots}/chart-*.png")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results_dir", type=pathlib.Path)
    parser.add_argument("--publish", type=pathlib.Path, metavar="REPO_ROOT")
    args = parser.parse_args()
    if not args.results_dir.is_dir():
        fail(f"{args.results_dir}: not a folder (run tools/dev bench)")
    results = collect(args.results_dir)
    (args.results_dir / "results.json").write_text(json.dumps(results, indent=2) + "\n")
    chart_lights(results, args.results_dir / "chart-lights.png")
    chart_frontend(results, args.results_dir / "chart-frontend.png")
    chart_passes(results, args.results_dir / "chart-passes.png")
    (args.results_dir / "results.md").write_text(markdown(results))
    print(f"bench_report: wrote {args.results_dir}/results.json, results.md and the charts")
    if args.publish:
        publish(args.results_dir, args.publish)


if __name__ == "__main__":
    main()
