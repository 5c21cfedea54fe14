#!/usr/bin/env python3
"""Do the includes of src/ and render/ run down the layers only (docs/design.md, "The layers")?

    tests/tools/check_layers.py [SOURCE_DIR]

Each folder below may include itself and the folders its entry lists, nothing else; a folder not in the
table is refused too, so that a new one is placed on purpose. Prints every include that breaks the table
(file:line, the include, what the folder may include) and exits 1; exits 0 when there is none.
"""
import pathlib
import re
import sys

# The layers from the ground up. A folder's entry is what it may include besides itself.
BASE = ["common"]
ENGINE = BASE + ["io", "scene", "model"]
MAY_INCLUDE = {
    "common": [],
    "process": BASE,
    "io": BASE,  # io/states too
    "render": BASE + ["io", "process"],
    "plots": BASE + ["io", "process"],
    "scene": BASE + ["io"],
    "model": BASE + ["io", "scene"],
    "world": ENGINE,
    "analysis": ENGINE,
    "interop": ENGINE,
    "sim": ENGINE + ["world"],
    "observers": ENGINE + ["world", "sim", "analysis"],
}
LIBRARIES = ENGINE + ["process", "render", "plots", "world", "sim", "analysis", "interop", "observers"]
# The commands (src/app/<folder>): each may include the libraries, app/exit_status.h, and the commands listed.
APP = {
    "chain": [],
    "report": [],
    "run": ["chain", "report"],
    "bench": ["chain"],
    "export": ["chain", "run"],
    "render": ["run"],
    "sweep": ["chain", "run"],
    "verify": ["chain", "run", "sweep"],
    "calibrate": ["chain", "run", "sweep"],
    "check": ["chain", "run", "verify"],
}
# The files of src/app/ itself: the command table (app/command_line.h) declares every command's options and calls
# its function, so it may include the libraries and every command; a command includes only app/exit_status.h of them.
APP_TOP = "app"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(path: pathlib.Path, root: pathlib.Path) -> str:
    """'sim' for src/sim/x.cpp, 'app/run' for src/app/run/x.cpp, 'render' for render/x.cpp, 'main' for main.cpp."""
    rel = path.relative_to(root).parts
    if rel[0] == "render":
        return "render"
    if len(rel) == 2:  # src/main.cpp
        return "main"
    if rel[1] == "app":
        return "app/" + rel[2] if len(rel) > 3 else "app"
    return rel[1]


def target_of(include: str) -> str | None:
    """The folder an include names ('app/run' for "app/run/x.h"), None for generated or local headers."""
    parts = include.split("/")
    if len(parts) == 1:
        return None  # version.h (generated)
    if parts[0] == "app":
        return "app/" + parts[1] if len(parts) > 2 else "app"
    return parts[0]


def allowed(source: str, target: str, include: str) -> bool:
    if source == target or source == "main":
        return True
    if source == APP_TOP:
        return target in LIBRARIES or (target.startswith("app/") and target[4:] in APP)
    if source.startswith("app/"):
        command = source[4:]
        if target in LIBRARIES or include == "app/exit_status.h":
            return True
        return target.startswith("app/") and target[4:] in APP.get(command, [])
    return target in MAY_INCLUDE.get(source, [])


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2]).resolve()
    files = sorted(p for d in ("src", "render") for p in (root / d).rglob("*") if p.suffix in (".h", ".cpp"))
    problems = []
    for path in files:
        source = folder_of(path, root)
        if source != "main" and not source.startswith("app") and source not in MAY_INCLUDE:
            problems.append(f"{path.relative_to(root)}: the folder {source}/ is not in the layer table")
            continue
        if source.startswith("app/") and source[4:] not in APP:
            problems.append(f"{path.relative_to(root)}: the command folder {source}/ is not in the layer table")
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = target_of(m.group(1))
            if target is None or allowed(source, target, m.group(1)):
                continue
            may = APP.get(source[4:], []) if source.startswith("app/") else MAY_INCLUDE.get(source, [])
            problems.append(f"{path.relative_to(root)}:{number}: #include \"{m.group(1)}\" runs back up the layers "
                            f"({source}/ may include {', '.join(may) or 'nothing else'})")
    print("\n".join(problems) if problems else f"{len(files)} files: every include runs down the layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
