"""jsoncmp.py OLD NEW: the same JSON values with keys in the same order; reals equal to 10
significant digits (the hand-written JSON of the chaos commands printed some reals with %.10g,
jansson prints every real round-trippably), everything else exactly equal. Exit 1 naming the
first difference."""
import json
import math
import sys


class Obj(list):
    """A JSON object as its (key, value) pairs, in file order."""


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f, object_pairs_hook=Obj)


def diff(a, b, where):
    if isinstance(a, Obj) and isinstance(b, Obj):
        ka, kb = [k for k, _ in a], [k for k, _ in b]
        if ka != kb:
            return f"{where}: keys {ka} != {kb}"
        for (k, x), (_, y) in zip(a, b):
            r = diff(x, y, f"{where}.{k}")
            if r:
                return r
        return None
    if isinstance(a, list) and isinstance(b, list) and not isinstance(a, Obj) and not isinstance(b, Obj):
        if len(a) != len(b):
            return f"{where}: length {len(a)} != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            r = diff(x, y, f"{where}[{i}]")
            if r:
                return r
        return None
    num = (int, float)
    if isinstance(a, num) and isinstance(b, num) and not isinstance(a, bool) and not isinstance(b, bool):
        if a == b or math.isclose(a, b, rel_tol=6e-10):
            return None
    elif type(a) is type(b) and a == b:
        return None
    return f"{where}: {a!r} != {b!r}"


r = diff(load(sys.argv[1]), load(sys.argv[2]), "$")
if r:
    print(f"{sys.argv[2]}: {r}")
    sys.exit(1)
