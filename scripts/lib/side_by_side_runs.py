"""The runs a side-by-side speed script left in its folder: OUT/{old,new}_g<guess>_r<repeat>/
metrics.json, grouped by (label, guess)."""
import glob, json, os, re


def load_runs(out):
    runs = {}
    for p in glob.glob(os.path.join(out, "*_g*_r*", "metrics.json")):
        label, g, _ = re.match(r"(old|new)_g(\d)_r(\d+)", os.path.basename(os.path.dirname(p))).groups()
        runs.setdefault((label, int(g)), []).append(json.load(open(p)))
    return runs


def table_inputs(argv):
    """The tabulating step's arguments (OUT OLD_SHA NEW_SHA EXTRA) and OUT's runs."""
    out, old_sha, new_sha, extra = argv[1:5]
    return out, old_sha, new_sha, extra, load_runs(out)
