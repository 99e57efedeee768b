#!/usr/bin/env python3
"""Lists the product's functions longer than a limit (docs/architecture.md: no function over 80 lines).

A function here is a brace block opened at namespace level (a line at depth 0 of the file's braces, outside
namespaces, classes and structs) or a member function defined inside a class body. Its length counts the
lines from the line that opens it to the line that closes it. Lambdas count as part of the function that
holds them. The scan reads braces outside comments, strings and character literals; it is a reviewer's
check, not a C++ parser, and `--list` prints every function it found so that a miss can be seen.

  scripts/check_function_length.py [--limit 80] [--list] [DIR...]

Exit status 1 when a function is over the limit (each printed as FILE:LINE: N lines: its first line).
"""
import argparse
import pathlib
import re
import sys

PRODUCT_DIRS = ["sim", "io", "session", "batch", "figure", "ui", "python", "app", "bench"]
SCOPE_RE = re.compile(r"^\s*(namespace\b|(template\s*<.*>\s*)?(class|struct|union)\b[^;()]*$|extern\s+\"C\")")


def strip_code(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, end))
            i = end
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(first line number, length in lines, header text) of each function block in the file."""
    code = strip_code(path.read_text(errors="replace"))
    stack = []  # per open brace: 'scope' (namespace/class) or 'func' or 'block'
    found = []
    line = 1
    header_start = 0  # index of the text since the last ; { } at this level
    for i, ch in enumerate(code):
        if ch == "\n":
            line += 1
        elif ch == "{":
            head = code[header_start:i]
            inside_func = any(k == "func" for k, _, _ in stack)
            if inside_func:
                kind = "block"
            elif SCOPE_RE.match(head.strip().split("\n")[-1] if head.strip() else "") or re.search(
                    r"\b(namespace|class|struct|union|enum)\b[^()]*$", head):
                kind = "scope"
            elif ")" in head or "PYBIND11_MODULE" in head:
                kind = "func"
            else:
                kind = "block"  # an initializer list or an array at namespace level
            first = line - head.rstrip().count("\n") if kind == "func" else line
            hl = head.strip().split("\n")
            stack.append((kind, first, " ".join(x.strip() for x in hl)[-100:]))
            header_start = i + 1
        elif ch == "}":
            if stack:
                kind, first, head = stack.pop()
                if kind == "func":
                    found.append((first, line - first + 1, head))
            header_start = i + 1
        elif ch == ";":
            header_start = i + 1
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dirs", nargs="*", help="directories to scan (default: the product's)")
    ap.add_argument("--limit", type=int, default=80)
    ap.add_argument("--list", action="store_true", help="print every function found, with its length")
    args = ap.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent
    dirs = [pathlib.Path(d) for d in args.dirs] or [root / d for d in PRODUCT_DIRS]
    over = 0
    for d in dirs:
        for path in sorted(list(d.rglob("*.cpp")) + list(d.rglob("*.h"))):
            if "build" in path.parts:
                continue
            for first, length, head in functions(path):
                rel = path.relative_to(root) if path.is_absolute() and root in path.parents else path
                if args.list or length > args.limit:
                    print(f"{rel}:{first}: {length} lines: {head}")
                over += length > args.limit
    if over:
        print(f"{over} function(s) over {args.limit} lines", file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
