#!/usr/bin/env python3
"""Whether two sweep directories hold the same sweep, timing fields aside.

same_sweep.py A B compares kpis.csv (without its time_ms column), table.md (without the time_ms
table and column), improvements.svg (without the time_ms bars), every plan JSON (without any
time_ms key) and every picture (without the time that ends its title). It prints each difference and
exits 1 when there is one. Written apart from the sweep's own code: it reads only the files.
"""
import csv
import io
import json
import os
import re
import sys


def kpis(text):
    rows = list(csv.reader(io.StringIO(text)))
    drop = rows[0].index("time_ms")
    return [[v for i, v in enumerate(r) if i != drop] for r in rows]


def table(text):
    out, skipping, drop = [], False, None
    for line in text.splitlines():
        if line.startswith("#### "):
            skipping = line == "#### time_ms"
        if skipping:
            continue
        cells = line.split("|")
        if "time_ms" in [c.strip() for c in cells] or (drop is not None and line.startswith("|")):
            if drop is None:
                drop = [c.strip() for c in cells].index("time_ms")
            cells = cells[:drop] + cells[drop + 1:]
        else:
            drop = None
        out.append("|".join(cells))
    return out


def chart(text):
    out, group = [], []
    for line in text.splitlines():
        group.append(line)
        m = re.search(r"text-anchor='middle'>([a-z_]+)</text>", line)
        if m:
            if m.group(1) != "time_ms":
                out += group
            group = []
    return out + group


def plan(text):
    def strip(o):
        if isinstance(o, dict):
            return {k: strip(v) for k, v in o.items() if k != "time_ms"}
        if isinstance(o, list):
            return [strip(v) for v in o]
        return o
    return strip(json.loads(text))


def picture(text):
    # The title ends with the time, "…" when the title was cut to fit.
    return re.sub(r", [0-9.]*(?: ?ms| ?…)</text>", "</text>", text)


def files(d, sub):
    p = os.path.join(d, sub)
    return sorted(os.listdir(p)) if os.path.isdir(p) else []


def main(a, b):
    differences = []
    def same(name, norm):
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if not os.path.exists(pa) or not os.path.exists(pb):
            differences.append(f"{name}: in only one of them")
        elif norm(open(pa).read()) != norm(open(pb).read()):
            differences.append(f"{name}: differs")
    same("kpis.csv", kpis)
    same("table.md", table)
    same("improvements.svg", chart)
    for sub, norm in (("plans", plan), ("pictures", picture)):
        if files(a, sub) != files(b, sub):
            differences.append(f"{sub}/: other files")
        for f in files(a, sub):
            same(os.path.join(sub, f), norm)
    for d in differences:
        print(d)
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
