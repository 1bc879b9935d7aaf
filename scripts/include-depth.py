#!/usr/bin/env python3
"""Prints, for every public header of include/prominent/, the deepest chain of prominent headers it
includes (levels counted from the header itself = 1), and which public algorithm headers it includes.
Exits 1 when a chain is deeper than the limit (default 4) or a public header includes another public
algorithm header. Usage: scripts/include-depth.py [--limit N]"""
import os, re, sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'include')
limit = int(sys.argv[sys.argv.index('--limit') + 1]) if '--limit' in sys.argv else 4
include_re = re.compile(r'^\s*#\s*include\s*<(prominent/[^>]+)>', re.M)
cache = {}

def includes(name):
    path = os.path.join(root, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return include_re.findall(f.read())

def chain(name, seen=()):
    if name in cache:
        return cache[name]
    best = [name]
    for child in includes(name):
        if child in seen:
            continue
        sub = chain(child, seen + (name,))
        if len(sub) + 1 > len(best):
            best = [name] + sub
    cache[name] = best
    return best

# public headers that hold value types only (no algorithm): including them reaches no helper
value_headers = ('prominent/parameters.h', 'prominent/length.h', 'prominent/differential_quantities.h',
                 'prominent/Normal_equations_svd_traits.h')

def is_algorithm(name):  # a public algorithm header: directly under include/prominent/
    return name.count('/') == 1 and name not in value_headers

failed = False
publics = sorted('prominent/' + f for f in os.listdir(os.path.join(root, 'prominent')) if f.endswith('.h'))
for name in publics:
    c = chain(name)
    others = [i for i in includes(name) if is_algorithm(i) and i != name]
    bad = len(c) > limit or others
    failed |= bool(bad)
    print(f"{len(c)}  {name}: {' -> '.join(x.replace('prominent/', '') for x in c[1:])}"
          + (f"   INCLUDES PUBLIC ALGORITHM HEADERS {others}" if others else ''))
print('deepest:', max(len(chain(n)) for n in publics), '(limit', limit, ')')
sys.exit(1 if failed else 0)
