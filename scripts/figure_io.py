"""What every plotting script of fivelink does the same way.

- save_png: a figure is written to a temporary name and renamed, so a crash
  never leaves a half-written PNG under the final name.
- json_to_png_main: the command line of a script that draws one JSON file
  into one PNG (`NAME.py IN.json OUT.png`): usage and exit 2 on a wrong
  argument count, a one-line error naming the file and exit 1 on a bad
  file, the written path on stdout and exit 0.
"""

import json
import os
import sys


def save_png(fig, out, **savefig_args):
    """Writes `fig` to `out` through out + ".tmp.png", then closes it."""
    import matplotlib.pyplot as plt

    tmp = out + ".tmp.png"
    try:
        fig.savefig(tmp, format="png", **savefig_args)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    finally:
        plt.close(fig)
    os.replace(tmp, out)


def write_json_atomic(path, doc):
    """Writes `doc` as indented JSON to `path` through path + ".tmp"."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


def json_to_png_main(argv, prog, what, draw):
    """Runs `draw(doc, out_png)` for `prog IN.json OUT.png` (argv without prog)."""
    if len(argv) != 2:
        print(f"usage: {prog} {what}.json OUT.png", file=sys.stderr)
        return 2
    try:
        with open(argv[0]) as f:
            doc = json.load(f)
        draw(doc, argv[1])
    except (OSError, ValueError, KeyError, TypeError, AttributeError, IndexError) as e:
        print(f"{prog}: {argv[0]}: {e}", file=sys.stderr)
        return 1
    print(argv[1])
    return 0
