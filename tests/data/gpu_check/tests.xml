<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="Linux" tests="2" failures="1" disabled="0" skipped="0" hostname="" time="1" timestamp="2026-12-25T00:00:00">
  <testcase name="EveryScene/SceneGolden.MatchesGolden/shadows_deferred_ldr" classname="EveryScene/SceneGolden.MatchesGolden/shadows_deferred_ldr" time="1" status="fail">
    <failure message="Failed"/>
    <system-out>golden_test.cpp:40: Failure
Expected: within tolerance, 3.1% of the pixels differ</system-out>
  </testcase>
  <testcase name="best_practices_demo" classname="best_practices_demo" time="1" status="run">
    <system-out>-- demo: no warning outside the allow-list</system-out>
  </testcase>
</testsuite>
