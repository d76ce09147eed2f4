#!/usr/bin/env python3
"""Subset of a hairstyle database file (.hdb, format in algorithms/singleview/HairstyleDatabase.h) by its
recipe: keeps the stored examples whose expanded style (DatabaseRecipe: families expanded in order,
named "<preset>-<index>") satisfies a Python expression over p (the style's keys) and i (its index).
The hash is kept, so use the result with `single-view --db` or HAIRDIG_SV_DB, not as a cache.
Example: filter_database.py resources/database/portraits.json cache/default.hdb flat.hdb "p.get('volume_mm', 0) < 10"
"""
import json, struct, sys, itertools
recipe, src, dst, expr = sys.argv[1:5]
r = json.load(open(recipe))
styles = []
for f in r['families']:
    base = dict(f.get('set', {})); base['preset'] = f['preset']
    vary = f.get('vary', [])
    lists = [list(v.items())[0] for v in vary]
    for combo in itertools.product(*[vals for _, vals in lists]):
        p = dict(base)
        for (k, _), val in zip(lists, combo): p[k] = val
        styles.append(p)
keep = set()
for i, p in enumerate(styles):
    name = "%s-%d" % (p['preset'], i)
    if eval(expr, {}, {'p': p, 'i': i}): keep.add(name)
b = open(src, 'rb').read()
head = b[:8 + 4 + 8 + 4]
count, fp = struct.unpack_from('<II', b, 24)
off = 32; out = []
for _ in range(count):
    (nl,) = struct.unpack_from('<I', b, off); name = b[off + 4: off + 4 + nl].decode()
    ns, npp = struct.unpack_from('<II', b, off + 4 + nl)
    end = off + 4 + nl + 8 + ns * npp * 12
    if name in keep: out.append(b[off:end])
    off = end
assert off == len(b), (off, len(b))
open(dst, 'wb').write(head + struct.pack('<II', len(out), fp) + b''.join(out))
print(len(styles), 'styles in recipe;', count, 'in db;', len(out), 'kept')
