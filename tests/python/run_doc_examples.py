"""Runs every ```python block of a Markdown file, in order, in one namespace, in a temporary folder
(docs/python.md's examples are tested as written). KEYSWARM_SOURCE_DIR is the source tree."""

import os
import pathlib
import re
import sys
import tempfile

text = pathlib.Path(sys.argv[1]).read_text(encoding="utf-8")
blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
assert blocks, "no python examples found"
examples = pathlib.Path(os.environ["KEYSWARM_SOURCE_DIR"]) / "resources" / "examples"
with tempfile.TemporaryDirectory() as tmp:
    os.chdir(tmp)
    (pathlib.Path(tmp) / "howdy.keyswarm").write_bytes((examples / "howdy.keyswarm").read_bytes())
    namespace = {"__name__": "__doc_examples__"}
    for i, block in enumerate(blocks, 1):
        try:
            exec(compile(block, f"{sys.argv[1]} example {i}", "exec"), namespace)
        except Exception:
            print(f"example {i} failed:\n{block}", file=sys.stderr)
            raise
print(f"{len(blocks)} passed, 0 failed")
