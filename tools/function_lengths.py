#!/usr/bin/env python3
"""Function lengths in src/, from universal-ctags: each definition's first line to its closing
brace. Prints the median, p90, the counts over 60 and over 100 lines, and the longest.

  tools/function_lengths.py [--top N] [--max LINES] [--few N:LINES] [DIR]

With --max, exits 1 when a function is longer than LINES; with --few N:LINES, when more than N
are longer than LINES. The test Layout.FunctionsAreShort holds src/ to --max 80 --few 10:60."""
import argparse, json, statistics, subprocess, sys

p = argparse.ArgumentParser()
p.add_argument("dir", nargs="?", default="src")
p.add_argument("--top", type=int, default=15)
p.add_argument("--max", type=int, default=0)
p.add_argument("--few", default="")
a = p.parse_args()
out = subprocess.run(["ctags", "-R", "--languages=C++", "--kinds-C++=f", "--fields=+ne",
                      "--output-format=json", "-f", "-", a.dir],
                     capture_output=True, text=True, check=True).stdout
funcs = []
for line in out.splitlines():
    t = json.loads(line)
    if t.get("_type") == "tag" and "end" in t:
        name = (t["scope"].split("::")[-1] + "::" if t.get("scopeKind") in ("class", "struct") else "") + t["name"]
        funcs.append((t["end"] - t["line"] + 1, name, f'{t["path"]}:{t["line"]}'))
funcs.sort(reverse=True)
n = [f[0] for f in funcs]
q = statistics.quantiles(n, n=10)
print(f"{len(n)} functions: median {statistics.median(n):g}, p90 {q[8]:g}, "
      f"over 60: {sum(x > 60 for x in n)}, over 80: {sum(x > 80 for x in n)}, over 100: {sum(x > 100 for x in n)}")
for length, name, where in funcs[:a.top]:
    print(f"{length:5d}  {name}  {where}")
bad = False
if a.max and n[0] > a.max:
    print(f"error: {sum(x > a.max for x in n)} functions are over {a.max} lines", file=sys.stderr)
    bad = True
if a.few:
    most, lines = (int(v) for v in a.few.split(":"))
    over = sum(x > lines for x in n)
    if over > most:
        print(f"error: {over} functions are over {lines} lines, more than {most}", file=sys.stderr)
        bad = True
sys.exit(1 if bad else 0)
