"""Counts test cases in GoogleTest / rostest JUnit XML result files.

Usage: count_test_results.py RESULTS_DIR
Prints each failed case with its message, then one line "N passed, N failed[, N skipped]".
Exits 1 when a case failed, a result file is unreadable, or no case ran.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main():
    results = sys.argv[1]
    passed = failed = skipped = 0
    files = sorted(glob.glob(os.path.join(results, "**", "*.xml"), recursive=True))
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            print(f"unreadable result file {path}: {e}")
            failed += 1
            continue
        # A suite's own errors and failures beyond those of its cases: a test that never
        # reached its cases (setUpClass raised, a time limit hit) leaves a suite with
        # errors="1" and no case.
        for suite in ([root] if root.tag == "testsuite" else []) + root.findall("testsuite"):
            declared = int(suite.get("errors") or 0) + int(suite.get("failures") or 0)
            found = sum(1 for c in suite.iter("testcase")
                        if c.findall("failure") + c.findall("error"))
            if declared > found:
                failed += declared - found
                print(f"FAILED suite {suite.get('name')} ({os.path.basename(path)}): "
                      f"{declared - found} error(s) outside its test cases (set-up failed or "
                      f"a time limit was hit; the test's log holds the reason)")
        for case in root.iter("testcase"):
            name = f"{case.get('classname')}.{case.get('name')}"
            problems = case.findall("failure") + case.findall("error")
            if problems:
                failed += 1
                text = (problems[0].get("message") or problems[0].text or "").strip()
                print(f"FAILED {name} ({os.path.basename(path)}): {text[:2000]}")
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    sys.exit(1 if failed or passed == 0 else 0)


if __name__ == "__main__":
    main()
