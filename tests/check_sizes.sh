#!/usr/bin/env bash
# Fails when a C++ source or header is over 500 lines or a function (a TEST body included) is
# over 80: the project's size limits. Comments, strings and character literals are blanked
# before the braces are counted; a function runs from the first line of its signature to its
# closing brace, and a lambda counts toward the function around it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec python3 - "$root" <<'PY'
import os, re, sys

root = sys.argv[1]
MAX_FUNCTION, MAX_FILE = 80, 500


def blank(text):
    """text with comments and literals replaced by spaces, newlines kept."""
    out, i, n = [], 0, len(text)
    spaces = lambda s: re.sub(r"[^\n]", " ", s)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif text.startswith('R"', i) and re.match(r'R"([^(\s]*)\(', text[i:]):
            end = ")" + re.match(r'R"([^(\s]*)\(', text[i:]).group(1) + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
        elif c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
            j = i + 1
            out.append(c)
            i = j
            continue
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j += 1
        else:
            out.append(c)
            i += 1
            continue
        out.append(spaces(text[i:j]))
        i = j
    return "".join(out)


SIGNATURE_END = re.compile(r"\)\s*(const|noexcept|override|final|mutable|->[^{]*|\s)*$")
NOT_A_FUNCTION = re.compile(r"(namespace|class|struct|enum|union|extern|if|for|while|switch|catch)\b")


def oversized_functions(text):
    s = blank(text)
    stack, last = [], 0  # stack: the start line of a function's body, or None for a block
    for m in re.finditer(r"[{};]", s):
        if m.group() == "{":
            head = s[last:m.start()]
            is_function = (not any(x is not None for x in stack) and SIGNATURE_END.search(head.strip())
                           and not NOT_A_FUNCTION.match(head.strip()) and not re.search(r"=\s*\[", head))
            start = s.count("\n", 0, last + len(head) - len(head.lstrip())) + 1
            stack.append((start, re.sub(r"\s+", " ", head.strip())[:60]) if is_function else None)
        elif m.group() == "}" and stack:
            top = stack.pop()
            if top is not None:
                length = s.count("\n", 0, m.start()) + 1 - top[0] + 1
                if length > MAX_FUNCTION:
                    yield top[0], length, top[1]
        last = m.end()


problems = []
for folder, dirs, files in os.walk(root):
    dirs[:] = sorted(d for d in dirs if not d.startswith((".", "build")))
    for name in sorted(files):
        if not name.endswith((".cpp", ".hpp", ".h", ".cc")):
            continue
        path = os.path.join(folder, name)
        rel = os.path.relpath(path, root)
        text = open(path, encoding="utf-8", errors="replace").read()
        lines = text.count("\n")
        if lines > MAX_FILE:
            problems.append(f"{rel}: {lines} lines (at most {MAX_FILE})")
        for line, length, head in oversized_functions(text):
            problems.append(f"{rel}:{line}: a function of {length} lines (at most {MAX_FUNCTION}): {head}")
for p in problems:
    print("sizes: " + p)
if problems:
    sys.exit(1)
print(f"sizes: every file within {MAX_FILE} lines and every function within {MAX_FUNCTION}")
PY
