"""Code inputs of the workflow's rules: the project modules a rule's script imports.

Snakemake reruns a job when one of its declared inputs changes; a script's own text is
tracked by Snakemake itself, the package modules it imports are not. ``import_closure``
follows the ``stf``, ``rheology`` and ``rmm`` imports of a script transitively (static parse,
no import), so a rule declares exactly the modules its result depends on.
"""

from __future__ import annotations

import ast
from pathlib import Path

#: project packages and their folders, relative to the repository root
PACKAGES = {"stf": Path("workflow/stf"), "rheology": Path("workflow/rheology"), "rmm": Path("rmm")}


def _imported_names(tree: ast.AST) -> list[str]:
    """Dotted names an AST imports (``from a.b import c`` gives a.b and a.b.c)."""
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.append(node.module)
            names += [f"{node.module}.{alias.name}" for alias in node.names]
    return names


def _module_file(name: str, root: Path) -> Path | None:
    """The file of a project module ``name`` (a package's ``__init__.py``), or None."""
    parts = name.split(".")
    if parts[0] not in PACKAGES:
        return None
    base = (
        root / PACKAGES[parts[0]] / Path(*parts[1:])
        if len(parts) > 1
        else root / PACKAGES[parts[0]]
    )
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _sibling_file(name: str, importer: Path) -> Path | None:
    """A top-level module ``name`` beside a rule script (Snakemake puts the scripts folder on
    the path, e.g. workflow/scripts/rule_io.py), or None."""
    candidate = importer.parent / f"{name}.py"
    if "." not in name and importer.parent.name == "scripts" and candidate.is_file():
        return candidate
    return None


def import_closure(*scripts: str | Path, root: str | Path = ".") -> list[str]:
    """Sorted repository-relative paths of the project modules ``scripts`` import, directly or
    through other project modules, and the sibling modules of the scripts folder they import
    (the scripts themselves are not listed)."""
    root = Path(root)
    start = [root / s for s in scripts]
    seen: set[Path] = set()
    todo = list(start)
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for name in _imported_names(ast.parse(path.read_text(), filename=str(path))):
            sibling = _sibling_file(name, path)
            if sibling is not None and sibling not in seen:
                todo.append(sibling)
            parts = name.split(".")
            # importing a.b.c runs the packages a and a.b first
            for k in range(1, len(parts) + 1):
                found = _module_file(".".join(parts[:k]), root)
                if found is not None and found not in seen:
                    todo.append(found)
    return sorted(str(p.relative_to(root)) for p in seen - set(start))
