#!/usr/bin/env python3
"""The house in numbers, for a refactor's before and after (docs/code-layout.md):
files and lines per folder, the longest functions, include-path entries and library targets.

    python3 tools/house_numbers.py [REPOSITORY]     (default: the repository this script is in)

A function is found by its braces: a '{' after a ')' that is not a control statement, a lambda
or an initializer opens a body, its matching '}' closes it; comments and strings are skipped.
Good enough to rank functions by length, not a C++ parser."""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
folders = []
for top in ("src", "third_party_adapters"):
    base = os.path.join(root, top)
    for name in sorted(os.listdir(base)):
        path = os.path.join(base, name)
        if os.path.isdir(path):
            folders.append((f"{top}/{name}", path))
folders.append(("src (main.cpp)", None))


def strip(text):
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\\n])*"', '""', text)
    text = re.sub(r"'(\\.|[^'\\\n])'", "''", text)
    return text


def functions(path):
    text = strip(open(path, encoding="utf-8").read())
    found, stack, head_start = [], [], 0
    for i, ch in enumerate(text):
        if ch in ";{}":
            if ch == "{":
                head = text[head_start:i]
                words = head.strip()
                is_function = (")" in words and not re.search(r"\b(if|for|while|switch|catch|do|else)\b\s*\(?[^)]*$", words)
                               and not re.search(r"\]\s*\([^)]*\)[^)]*$", words) and "=" not in words.split("(")[0]
                               and not any(f for f in stack if f))
                name = re.findall(r"([A-Za-z_~][A-Za-z_0-9:<>~]*)\s*\(", words)
                stack.append((name[0] if name else "?", text.count("\n", 0, i) + 1) if is_function else None)
            elif ch == "}" and stack:
                top = stack.pop()
                if top:
                    found.append((text.count("\n", 0, i) + 1 - top[1] + 1, top[0], path))
            head_start = i + 1
    return found


rows, all_functions = [], []
for label, path in folders:
    files = ([os.path.join(path, f) for f in sorted(os.listdir(path)) if f.endswith((".cpp", ".hpp"))] if path
             else [os.path.join(root, "src", "main.cpp")])
    lines = sum(sum(1 for _ in open(f, encoding="utf-8")) for f in files)
    rows.append((label, len(files), lines))
    for f in files:
        all_functions += functions(f)

print("| folder | files | lines |\n|---|---|---|")
for label, n, lines in rows:
    print(f"| {label} | {n} | {lines} |")
print(f"| all | {sum(r[1] for r in rows)} | {sum(r[2] for r in rows)} |")
print("\nlongest functions (lines, name, file):")
for length, name, path in sorted(all_functions, reverse=True)[:8]:
    print(f"  {length:4d}  {name}  {os.path.relpath(path, root)}")
cmake = open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8").read()
print("\nlibrary targets:", len(re.findall(r"^crushbox_layer\(", cmake, flags=re.M)) + len(re.findall(r"^\s*add_library\(", cmake, flags=re.M)) - (1 if "add_library(${name}" in cmake else 0))
includes = re.findall(r"target_include_directories\([^)]*\)", cmake)
print("include-path entries (project):", sorted(set(re.findall(r"\$\{CMAKE_SOURCE_DIR\}/([A-Za-z_/]+)", " ".join(includes)))))
