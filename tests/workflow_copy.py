"""Helpers of the workflow tests: a temporary copy of the workflow, Snakemake in it, its job counts and logs."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc", ".snakemake")


def copy_workflow(dst: Path) -> Path:
    shutil.copy(ROOT / "Snakefile", dst / "Snakefile")
    shutil.copytree(ROOT / "workflow", dst / "workflow", ignore=IGNORE)
    shutil.copytree(ROOT / "config", dst / "config", ignore=IGNORE)
    shutil.copytree(ROOT / "profiles", dst / "profiles", ignore=IGNORE)  # the default workflow profile
    return dst


def snakemake(cwd: Path, *args, package_root: Path = ROOT, timeout=120):
    """Run Snakemake in ``cwd`` with ``package_root`` first on PYTHONPATH (the dem that jobs import)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(package_root)] + [p for p in [env.get("PYTHONPATH")] if p])
    env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    p = subprocess.run(SNAKEMAKE + list(args), cwd=cwd, env=env, capture_output=True, text=True,
                       timeout=timeout)
    p.output = p.stdout + p.stderr
    return p


def job_counts(output: str) -> dict:
    """The 'Job stats' table of a Snakemake run or dry run: rule -> number of jobs (without 'total')."""
    counts, table = {}, False
    for line in output.splitlines():
        if line.startswith("Job stats:"):
            table, counts = True, {}
            continue
        if table:
            m = re.match(r"^(\w+)\s+(\d+)$", line.strip())
            if m and m.group(1) != "total":
                counts[m.group(1)] = int(m.group(2))
            elif m or (not line.strip() and counts):
                table = False
    return counts


def logs_of(workdir: Path, n=3000) -> str:
    out = []
    for log in sorted((workdir / "results" / "logs").rglob("*.log")):
        text = log.read_text(errors="replace")
        if text.strip():
            out.append(f"--- {log.relative_to(workdir)}\n{text[-n:]}")
    return "\n".join(out[-6:])
