#!/usr/bin/python3
"""The file reference is complete by construction: every key of the mechanism
schema (schema/ocmb-mechanism.schema.json, its $refs followed) has an entry in
the key tables of docs/file-format.md, and every entry there is a key of the
schema. A key path names a key inside its parents: `hexapod.struts[].base` for
a list's items, `NAME` for the keys a file chooses (additionalProperties).
An entry is a row of a table under the heading "## Keys" whose first cell is
one key path in backticks.
Usage: schema_coverage.py SOURCE_DIR"""
import json
import pathlib
import re

from checks import main_with_arguments


def resolve(schema, node):
    while "$ref" in node:
        node = schema["$defs"][node["$ref"].split("/")[-1]]
    return node


def variants(schema, node):
    """The node and the subschemas it is made of (oneOf, anyOf, allOf, then), $refs followed."""
    node = resolve(schema, node)
    yield node
    for key in ("oneOf", "anyOf", "allOf"):
        for sub in node.get(key, []):
            yield from variants(schema, sub)
    if "then" in node:
        yield from variants(schema, node["then"])


def keys(schema, node, prefix, out):
    for v in list(variants(schema, node)):
        for name, sub in v.get("properties", {}).items():
            path = prefix + "." + name if prefix else name
            out.add(path)
            keys(schema, sub, path, out)
        extra = v.get("additionalProperties")
        if isinstance(extra, dict):
            path = prefix + ".NAME" if prefix else "NAME"
            out.add(path)
            keys(schema, extra, path, out)
        items = v.get("items")
        if isinstance(items, dict):
            keys(schema, items, prefix + "[]", out)
    return out


def entries(page):
    """(key, line) of the rows of the section "## Keys" (its ### tables)."""
    found, fenced, inside = [], False, False
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        if line.startswith("```"):
            fenced = not fenced
        if not fenced and line.startswith("## "):
            inside = line.strip() == "## Keys"
        m = re.match(r"^\|\s*`([A-Za-z_][\w.\[\]]*)`\s*\|", line)
        if m and inside and not fenced:
            found.append((m.group(1), number))
    return found


def main(source):
    source = pathlib.Path(source)
    schema = json.loads((source / "schema/ocmb-mechanism.schema.json").read_text())
    in_schema = keys(schema, schema, "", set())
    page = source / "docs/file-format.md"
    listed = entries(page)
    in_page = {key for key, _ in listed}
    problems = ["%s: no entry in docs/file-format.md's key tables" % k for k in sorted(in_schema - in_page)]
    problems += ["docs/file-format.md:%d: `%s` is no key of the schema" % (n, k) for k, n in listed if k not in in_schema]
    seen = set()
    for k, n in listed:
        if k in seen:
            problems.append("docs/file-format.md:%d: `%s` has two entries" % (n, k))
        seen.add(k)
    for p in problems:
        print("FAIL", p)
    print("%d keys in the schema, %d entries in docs/file-format.md, %d problem(s)"
          % (len(in_schema), len(listed), len(problems)))
    return 1 if problems or len(in_schema) < 50 else 0


if __name__ == "__main__":
    main_with_arguments(main, __doc__, 1)
