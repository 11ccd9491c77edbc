#!/usr/bin/env python3
"""tools/gpu-check's last step: one Markdown summary of a check on this machine's device.

    gpu_check_summary.py --device REPORT.json --junit TESTS.xml --reports DIR --allow-list README.md
                         --out SUMMARY.md [--since EPOCH_SECONDS]

REPORT.json is the demo's frame report of one frame (the device's identity, limits and memory),
TESTS.xml ctest's JUnit output of the render tests, DIR the tests' output folder, where each
best-practices run left its report (best-practices-<scene>_best_practices_<variant>.json; only
reports written after --since count, so a filtered run does not show an older run's), README.md
the file with the allow-list between its "best-practices allow-list" markers. Prints the summary
and writes it to SUMMARY.md.
"""
import argparse
import collections
import json
import pathlib
import re
import xml.etree.ElementTree as ElementTree


def allow_list(readme):
    """The ids between the README's allow-list markers, one "- `ID`: why" a line."""
    allowed, inside = set(), False
    for line in pathlib.Path(readme).read_text().splitlines():
        if "best-practices allow-list begin" in line:
            inside = True
        elif "best-practices allow-list end" in line:
            inside = False
        elif inside and (match := re.match(r"^- `([A-Za-z0-9_-]+)`: .+", line)):
            allowed.add(match.group(1))
    if not allowed:
        raise SystemExit(f"gpu_check_summary: no allow-list in {readme}")
    return allowed


def test_results(junit):
    """(passed, failed as (name, first line of the failure)) from ctest's JUnit file."""
    if not pathlib.Path(junit).exists():
        return [], [("(ctest wrote no results)", str(junit))]
    passed, failed = [], []
    for case in ElementTree.parse(junit).getroot().iter("testcase"):
        name = case.get("name", "?")
        failure = case.find("failure")
        if failure is None and case.get("status", "run") != "fail":
            if case.find("skipped") is None:
                passed.append(name)
            continue
        output = (case.findtext("system-out") or "") + (failure.get("message", "") if failure is not None else "")
        # The first line that names a failure, and the one after it (gtest's "Expected: ...").
        lines = [line.strip() for line in output.splitlines() if line.strip()]
        at = next((i for i, line in enumerate(lines) if re.search(r"Failure|[Ee]rror", line)), None)
        reason = " ".join(lines[at:at + 2]) if at is not None else "see the log"
        failed.append((name, reason[:300]))
    return passed, failed


def best_practices(reports, since):
    """Warnings by id over every best-practices run, and the runs by scene."""
    by_id, by_run = collections.Counter(), {}
    for report in sorted(pathlib.Path(reports).glob("best-practices-*_best_practices_*.json")):
        if report.stat().st_mtime < since:
            continue
        warnings = json.loads(report.read_text()).get("validationWarnings", {})
        by_id.update(warnings)
        by_run[report.stem.removeprefix("best-practices-")] = sum(warnings.values())
    return by_id, by_run


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--device", required=True)
    parser.add_argument("--junit", required=True)
    parser.add_argument("--reports", required=True)
    parser.add_argument("--allow-list", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--since", type=float, default=0.0)
    args = parser.parse_args()

    device = json.loads(pathlib.Path(args.device).read_text())
    allowed = allow_list(args.allow_list)
    passed, failed = test_results(args.junit)
    by_id, by_run = best_practices(args.reports, args.since)
    not_allowed = {id: n for id, n in by_id.items() if id not in allowed}

    lines = ["# GPU check", ""]
    lines.append(f"- device: {device['device']} ({device['deviceType']})")
    lines.append(f"- driver: {device['deviceDriver']}; Vulkan {device['deviceVulkanVersion']}")
    if device.get("deviceProfile"):
        lines.append(f"- device profile laid over it: {device['deviceProfile']}")
    budget = device.get("memory", {}).get("budget", {})
    if budget:
        source = "VK_EXT_memory_budget" if budget.get("fromExtension") else "the heaps' sizes"
        lines.append(f"- device-local budget: {budget.get('bytes', 0) / 2**20:.0f} MiB ({source})")
    limits = device.get("deviceLimits", {})
    if limits:
        lines.append("- limits as used: " + ", ".join(f"{k} {v}" for k, v in limits.items()))
    lines += ["", f"## Render tests: {len(passed)} passed, {len(failed)} failed", ""]
    lines += [f"- FAILED `{name}`: {reason}" for name, reason in failed] or ["Every render test passed."]
    lines += ["", f"## Best practices: {sum(by_id.values())} warnings in {len(by_run)} runs", ""]
    if by_id:
        lines += ["| id | warnings | allowed |", "|---|---|---|"]
        for id, n in by_id.most_common():
            lines.append(f"| `{id}` | {n} | {'yes' if id in allowed else '**no**'} |")
    if not_allowed:
        lines += ["", "Outside the allow-list (engine/vulkan/README.md): " +
                  ", ".join(f"`{id}` x{n}" for id, n in sorted(not_allowed.items()))]
    if by_run:
        lines += ["", "Warnings a run: " + ", ".join(f"{run} {n}" for run, n in by_run.items())]
    text = "\n".join(lines) + "\n"
    pathlib.Path(args.out).write_text(text)
    print(text, end="")


if __name__ == "__main__":
    main()
