#!/usr/bin/env python3
"""Writes a variation of a shipped scene or view space for a CLI case.

usage: edit_json.py SRC DST [--exec CODE] [--replace OLD NEW]...

The file references in SRC (a scene's archetypes[].viewSpace, a view space's character) are made
relative to DST's folder, so DST loads with `--asset-root /`. CODE edits the document `d`; each
--replace then edits the written text (for what JSON objects cannot hold: duplicate keys, deep
nesting, escapes).
"""
import json
import os
import sys


def main(argv):
    src, dst, rest = argv[1], argv[2], argv[3:]
    d = json.load(open(src))
    here, there = os.path.dirname(os.path.abspath(src)), os.path.dirname(os.path.abspath(dst))

    def rebase(path):
        return os.path.relpath(os.path.join(here, path), there)

    for a in d.get("archetypes", []):
        a["viewSpace"] = rebase(a["viewSpace"])
    if "character" in d:
        d["character"] = rebase(d["character"])
    replaces = []
    while rest:
        if rest[0] == "--exec":
            exec(rest[1], {"d": d})
            rest = rest[2:]
        elif rest[0] == "--replace":
            replaces.append((rest[1], rest[2]))
            rest = rest[3:]
        else:
            sys.exit("edit_json.py: unknown argument " + rest[0])
    text = json.dumps(d, indent=1)
    for old, new in replaces:
        if old not in text:
            sys.exit("edit_json.py: %r not in %s" % (old, src))
        text = text.replace(old, new, 1)
    open(dst, "w").write(text)


if __name__ == "__main__":
    main(sys.argv)
