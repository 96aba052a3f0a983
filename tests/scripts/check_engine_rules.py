#!/usr/bin/env python3
"""The engine's code rules, checked on every file of src/ (a CTest test, engine_rules):
  - no getenv: the engine reads its settings from hb_param only;
  - no prints to stderr (fprintf(stderr, ...), std::cerr, perror): messages go through the
    status, hb_last_error and the progress callback;
  - no function longer than MAX_LINES lines, counted from the function's first line (its
    return type, or its template line) to its closing brace.
A function is a definition at namespace scope (the engine does not indent namespaces): a header
that starts in column 0, holds a parenthesis, ends in '{' with no ';' or '=' before it, and the
first '}' in column 0 after it. Member functions defined inside a class body are not measured.
Usage: check_engine_rules.py SRC_DIR [--max-lines N]; prints every violation, exits 1 if any."""
import os
import re
import sys

MAX_LINES = 120
# Functions allowed to be longer, with the reason: (path relative to src/, name) -> reason.
ALLOWED = {
    # 2 lines over; the polycube helper (issue 17) is rewriting methods/polycube/ on its own
    # branch: splitting it here would only make the two branches conflict.
    ("blocks/methods/polycube/polycube_map.cpp", "compute_polycube_map"):
        "methods/polycube internals belong to the polycube helper's branch",
}

FORBIDDEN = [
    (re.compile(r"\bgetenv\s*\("), "calls getenv"),
    (re.compile(r"\bfprintf\s*\(\s*stderr\b"), "prints to stderr"),
    (re.compile(r"\bstd::cerr\b"), "prints to std::cerr"),
    (re.compile(r"\bperror\s*\("), "prints to stderr (perror)"),
]
NOT_A_HEADER = re.compile(r"^(#|//|/\*|\*|namespace\b|}|struct\b|class\b|enum\b|union\b|using\b|typedef\b|extern\s+\"C\")")


def strip_comment(line):
    return re.sub(r"//.*$", "", line)


def functions(lines):
    """(name, first line, last line), 1-based, of every namespace-scope function definition."""
    out = []
    i, n = 0, len(lines)
    while i < n:
        line = lines[i]
        if not line or line[0].isspace() or NOT_A_HEADER.match(line):
            i += 1
            continue
        start = i - 1 if i > 0 and lines[i - 1].startswith("template") else i
        header = ""
        j = i
        while j < n:
            header += " " + strip_comment(lines[j]).strip()
            if header.rstrip().endswith("{") or ";" in header:
                break
            j += 1
        body_open = header.rstrip().endswith("{")
        before_brace = header.rstrip()[:-1]
        if body_open and "(" in header and ";" not in before_brace and "=" not in before_brace.split("(")[0]:
            k = j + 1
            while k < n and not lines[k].startswith("}"):
                k += 1
            m = re.search(r"([~\w:]+)\s*\(", header)
            out.append((m.group(1) if m else "?", start + 1, k + 1))
            i = k + 1
        else:
            i = j + 1
    return out


def main(argv):
    src = argv[1]
    limit = int(argv[argv.index("--max-lines") + 1]) if "--max-lines" in argv else MAX_LINES
    problems = []
    for root, _, files in os.walk(src):
        for f in sorted(files):
            if not f.endswith((".cpp", ".h", ".inl", ".c")):
                continue
            path = os.path.join(root, f)
            rel = os.path.relpath(path, src)
            with open(path, encoding="utf-8") as fh:
                lines = fh.read().split("\n")
            for no, line in enumerate(lines, 1):
                code = strip_comment(line)
                for pattern, what in FORBIDDEN:
                    if pattern.search(code):
                        problems.append("%s:%d: %s" % (rel, no, what))
            for name, first, last in functions(lines):
                length = last - first + 1
                if length > limit and (rel, name) not in ALLOWED:
                    problems.append("%s:%d: %s is %d lines (limit %d)" % (rel, first, name, length, limit))
    for p in problems:
        print(p)
    print("%d problem(s) in %s" % (len(problems), src))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
