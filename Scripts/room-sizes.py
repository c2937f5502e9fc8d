"""Sizes of the rooms: the longest C++ sources and functions, and the longest
Python functions, to keep the code in small rooms (no .cxx over about 700
lines, no function over about 150).

    python3 Scripts/room-sizes.py [--top N]

A C++ function is a body whose opening brace stands alone on a line at the
indentation of its signature (the project's Allman layout); lambdas and
class bodies are not counted as functions of their own.
"""
import argparse
import ast
import os
import re
import subprocess

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tracked(*patterns):
    out = subprocess.run(["git", "ls-files", *patterns], cwd=root, capture_output=True, text=True)
    return [p for p in out.stdout.split() if os.path.exists(os.path.join(root, p))]


def cxx_functions(path):
    """(name, lines) of the function bodies of a C++ file."""
    lines = open(os.path.join(root, path), encoding="utf-8").read().splitlines()
    found = []
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)\{\s*$", lines[i])
        prev = lines[i - 1] if i > 0 else ""
        sig = prev.strip()
        if m and sig.endswith(")") or (m and re.search(r"\)\s*(const|override|noexcept|final|\s)*$", sig)):
            indent = m.group(1)
            if re.match(r"^\s*(if|for|while|switch|else|do|try|catch)\b", sig) or sig.startswith("["):
                i += 1
                continue
            end = i + 1
            while end < len(lines) and not re.match(r"^%s\}" % re.escape(indent), lines[end]):
                end += 1
            head = i - 1  # a signature may span lines: its name is on the first
            while head > 0 and not re.match(r"^%s\S" % re.escape(indent), lines[head]):
                head -= 1
            first = lines[head].strip()
            name = re.sub(r"\(.*", "", first).split()[-1] if "(" in first else first
            found.append((name, end - i + 2))
            i = end
        i += 1
    return found


def python_functions(path):
    tree = ast.parse(open(os.path.join(root, path), encoding="utf-8").read())
    return [(n.name, n.end_lineno - n.lineno + 1) for n in ast.walk(tree)
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", type=int, default=8)
    args = ap.parse_args()
    sources = tracked("*.cxx", "*.h", "*.py")
    sizes = sorted(((sum(1 for _ in open(os.path.join(root, p), encoding="utf-8")), p) for p in sources),
                   reverse=True)
    print("Longest files (lines):")
    for n, p in sizes[:args.top]:
        print("  %5d  %s" % (n, p))
    funcs = []
    for p in sources:
        f = python_functions(p) if p.endswith(".py") else cxx_functions(p)
        funcs += [(n, name, p) for name, n in f]
    funcs.sort(reverse=True)
    print("Longest functions (lines):")
    for n, name, p in funcs[:args.top]:
        print("  %5d  %s  (%s)" % (n, name, p))
    over = [f for f in funcs if f[0] > 150]
    print("%d .cxx files over 700 lines, %d functions over 150 lines"
          % (sum(1 for n, p in sizes if p.endswith(".cxx") and n > 700), len(over)))


if __name__ == "__main__":
    main()
