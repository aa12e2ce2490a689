#!/usr/bin/python3
"""The run folder page's Python example (framework/RUN_FOLDER.md; it was the README's), run as the page prints it
on a run folder: it must draw its figure. And the page's HDF5 layout, its section "## The run folder", must stay
true: every dataset and attribute of run.h5 and of an xdmf frame is named there, and every dataset it names exists.

Usage: test_readme.py PAGE RUN_FOLDER (PAGE: framework/RUN_FOLDER.md; RUN_FOLDER made by
tests/python/xdmf_uniaxial.yaml)."""
import pathlib
import re
import subprocess
import sys
import tempfile

import h5py

readme, run = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
text = readme.read_text()


def expect(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


found = re.search(r"<!-- python example: begin -->\n```python\n(.*?)```\n<!-- python example: end -->", text, re.S)
expect(found, f"no python example between the markers in {readme}")
figure = run / "summary.png"
figure.unlink(missing_ok=True)
with tempfile.TemporaryDirectory() as tmp:
    script = pathlib.Path(tmp) / "example.py"
    script.write_text(found.group(1))
    done = subprocess.run(["/usr/bin/python3", str(script), str(run)], capture_output=True, text=True)
expect(done.returncode == 0, "the example failed:\n" + done.stderr)
expect(figure.is_file() and figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", "the example drew no PNG")
expect(figure.stat().st_size > 20000, f"the figure is nearly empty ({figure.stat().st_size} bytes)")

# The layout, in the section on the run folder.
section = text[text.index("## The run folder"):]
section = section[:section.index("\n## ", 1)]
quoted = set(re.findall(r"`([^`]+)`", section))


def names(path):
    datasets, attributes = set(), set()

    def visit(name, obj):  # returns None: visititems stops at the first object a visitor returns something for
        attributes.update(obj.attrs)
        if isinstance(obj, h5py.Dataset):
            datasets.add(name)

    with h5py.File(path, "r") as f:
        attributes.update(f.attrs)
        f.visititems(visit)
    return datasets, attributes


frame = sorted((run / "xdmf").glob("step_*.h5"))[-1]
datasets, attributes = set(), set()
for path in (run / "run.h5", frame):
    d, a = names(path)
    datasets |= d
    attributes |= a
missing = sorted(d for d in datasets if d not in quoted) + sorted(a for a in attributes if a not in quoted)
expect(not missing, f"the layout in {readme} does not name " + ", ".join(missing))
groups = {d.split("/")[0] for d in datasets} - {"flaws"}  # this run has no flaws
documented = {q for q in quoted if re.fullmatch(r"\w+/\w+", q) and q.split("/")[0] in groups}
stale = sorted(documented - datasets)
expect(not stale, f"{readme} names datasets that are not written: " + ", ".join(stale))
print(f"ok: the example drew {figure.stat().st_size} bytes; {len(datasets)} datasets, {len(attributes)} attributes named")
