"""Code versions of the engine's commands: a short hash of the sources that ``python -m dem <command>`` can run.

The workflow puts ``code_version("<command>")`` in every rule's params, so that Snakemake (rerun trigger
"params") reruns a job when the code it executes changes, and only then. The hash covers the command's
module and the transitive closure of its ``dem.*`` imports, found statically with :mod:`ast` (absolute and
relative imports, ``importlib.import_module("dem....")`` with a literal name; importing ``dem.a.b`` also runs
``dem/__init__.py`` and ``dem/a/__init__.py``), plus ``dem/__init__.py``, ``dem/__main__.py`` and the
command's own entry of ``COMMANDS`` in ``dem/cli.py`` (module and function prefix; not its help text and not
the rest of cli.py, so registering a new command reruns nothing). ``without`` names modules that a
command's path does not run (the quasi-static solver of an explicit run, ``dem.campaigns.QUASI_STATIC_MODULES``):
they and the modules only they import leave the hash. A command that is not registered hashes the whole
package (any change reruns it). A Python source counts by its syntax tree without docstrings
(:func:`source_digest`): editing a docstring, a comment or the layout reruns nothing. Not covered: modules
imported under computed names, and the versions of numpy, numba, scipy (every output's provenance records
them). Nothing here imports the package.
"""
from __future__ import annotations

import ast
import hashlib
import importlib.util
from functools import lru_cache
from pathlib import Path

#: file suffixes hashed when a command is unknown (the whole package: sources and data files)
PACKAGE_SUFFIXES = (".py", ".yaml", ".yml", ".json", ".toml", ".csv", ".txt")


def package_root() -> Path:
    """The directory of the ``dem`` package that ``python -m dem`` imports (found without importing it)."""
    spec = importlib.util.find_spec("dem")
    if spec is None or spec.origin is None:
        raise ModuleNotFoundError("the dem package is not importable; install it (make install) or set PYTHONPATH")
    return Path(spec.origin).resolve().parent


def module_file(root: Path, name: str):
    """dem.a.b -> root/a/b.py or root/a/b/__init__.py; None when it is not a module of the package."""
    parts = name.split(".")
    if parts[0] != "dem":
        return None
    base = root.joinpath(*parts[1:])
    for p in (base.with_suffix(".py"), base / "__init__.py"):
        if p.is_file():
            return p
    return None


def imported_modules(root: Path, path: Path, modname: str) -> set:
    """Names of the dem modules that one source file imports, with the packages that importing them runs."""
    names = _imported_names(path.read_bytes(), modname, path.name == "__init__.py")
    return {n for n in names if module_file(root, n) is not None}


@lru_cache(maxsize=None)
def _imported_names(source: bytes, modname: str, is_package: bool) -> frozenset:
    """Every module name a source imports (and its parents), parsed once per distinct source text."""
    tree = ast.parse(source)
    package = modname if is_package else modname.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join(anchor + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            found.add(base)
            found.update(f"{base}.{a.name}" for a in node.names)  # `from dem import laws` imports a module
        elif (isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", None))
              == "import_module" and node.args and isinstance(node.args[0], ast.Constant)
              and isinstance(node.args[0].value, str)):
            found.add(node.args[0].value)
    out = set()
    for name in found:
        parts = name.split(".")
        out.update(".".join(parts[:i]) for i in range(1, len(parts) + 1))
    return frozenset(out)


def import_closure(root: Path, modules, without=()) -> set:
    """Every dem module that importing ``modules`` executes (their parent packages included), not entering
    the modules of ``without``."""
    todo = [".".join(m.split(".")[:i]) for m in modules for i in range(1, m.count(".") + 2)]
    seen = set()
    while todo:
        m = todo.pop()
        if m in seen or m in without or module_file(root, m) is None:
            continue
        seen.add(m)
        todo.extend(imported_modules(root, module_file(root, m), m) - seen)
    return seen


def cli_commands(root: Path) -> dict:
    """``COMMANDS`` of root/cli.py (command -> (module, help[, prefix])), read with ast; {} when absent."""
    tree = ast.parse((root / "cli.py").read_bytes())
    for node in ast.walk(tree):
        if isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any(getattr(t, "id", None) == "COMMANDS" for t in targets):
                try:
                    return ast.literal_eval(node.value)
                except ValueError:
                    return {}
    return {}


def source_digest(path: Path) -> bytes:
    """What of a file can change what it does: a Python source's syntax tree without its string statements
    (docstrings; comments and layout are not in the tree), any other file's bytes."""
    data = path.read_bytes()
    if path.suffix != ".py":
        return data
    return _tree_digest(data)


@lru_cache(maxsize=None)
def _tree_digest(source: bytes) -> bytes:
    tree = ast.parse(source)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(body, list):
            kept = [s for s in body if not (isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant)
                                            and isinstance(s.value.value, str))]
            node.body = kept or [ast.Pass()]
    return ast.dump(tree, annotate_fields=False).encode()


def hash_files(root: Path, files, extra: str = "") -> str:
    """16 hex digits of SHA-256 over ``extra`` and each file's package-relative path and
    :func:`source_digest` (sorted by path)."""
    h = hashlib.sha256(extra.encode())
    for p in sorted(files):
        for chunk in (b"\0", p.relative_to(root).as_posix().encode(), b"\0", source_digest(p)):
            h.update(chunk)
    return h.hexdigest()[:16]


@lru_cache(maxsize=None)
def code_version(command: str | None = None, root: Path | None = None, without: tuple = ()) -> str:
    """``"<command>:<hash>"`` of the sources ``python -m dem <command>`` can run; ``"package:<hash>"`` if unknown.

    ``without``: modules the command's path does not import (names of the package); they and what only they
    import are not hashed.
    """
    root = Path(root) if root is not None else package_root()
    entry = cli_commands(root).get(command) if command else None
    modname = entry[0] if isinstance(entry, (tuple, list)) else entry
    if not isinstance(modname, str) or module_file(root, modname) is None:
        files = [p for p in root.rglob("*") if p.is_file() and p.suffix in PACKAGE_SUFFIXES
                 and "__pycache__" not in p.parts]
        return f"package:{hash_files(root, files)}"
    mods = import_closure(root, {modname, "dem", "dem.__main__"}, frozenset(without)) - {"dem.cli"}
    dispatch = repr((entry[0], *entry[2:]) if isinstance(entry, (tuple, list)) else entry)
    return f"{command}:{hash_files(root, [module_file(root, m) for m in mods], dispatch)}"
