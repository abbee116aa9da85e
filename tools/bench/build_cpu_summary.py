#!/usr/bin/env python3
"""Sums the log of tools/bench/cpu_launcher: CPU seconds (user + system) of the whole build,
by kind (library, test, benchmark and fuzz sources, the test PCH, links) and per target, and
the N most expensive translation units.
  python3 tools/bench/build_cpu_summary.py LOG [N]"""
import collections
import re
import sys


def kind(out):
    if not out.endswith('.o') and not out.endswith('.gch'):
        return 'link'
    if 'flypath_test_pch' in out:
        return 'pch'
    if 'fuzz_' in out:
        return 'fuzz'
    if '_benchmark.dir' in out:
        return 'bench'
    if '_test.dir' in out:
        return 'test'
    return 'lib'


rows = []
for line in open(sys.argv[1]):
    p = line.split()
    if len(p) < 4 or not p[0][0].isdigit() or '/cmTC_' in p[3] or p[3].startswith('cmTC_'):
        continue  # CMake's own compiler checks
    rows.append((float(p[0]) + float(p[1]), float(p[0]), float(p[1]), p[3]))
print('total %.0f CPU s (user %.0f, system %.0f), %d commands' %
      (sum(r[0] for r in rows), sum(r[1] for r in rows), sum(r[2] for r in rows), len(rows)))
by_kind = collections.defaultdict(float)
count = collections.Counter()
by_target = collections.defaultdict(float)
units = collections.Counter()
for cpu, _, _, out in rows:
    by_kind[kind(out)] += cpu
    count[kind(out)] += 1
    m = re.search(r'CMakeFiles/(\w+)\.dir/', out)
    target = m.group(1) if m else 'link'
    by_target[target] += cpu
    units[target] += 1
for k in sorted(by_kind, key=lambda k: -by_kind[k]):
    print('  %-5s %4d commands %7.1f s' % (k, count[k], by_kind[k]))
print('per target (compile commands; links counted together):')
for t in sorted(by_target, key=lambda t: -by_target[t]):
    print('  %-26s %3d %7.1f s' % (t, units[t], by_target[t]))
n = int(sys.argv[2]) if len(sys.argv) > 2 else 20
print('the %d most expensive:' % n)
for cpu, _, _, out in sorted(rows, reverse=True)[:n]:
    print('  %6.1f  %-5s %s' % (cpu, kind(out), out))
