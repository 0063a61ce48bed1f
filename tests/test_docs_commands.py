"""The snakemake command lines that README, docs, config examples and rule files show a user: Snakemake's
``--configfile`` takes every following word up to the next option as a config file, so a target written
after it is read as a file: the command fails (``FileNotFoundError: 'own_material'``), or, for a JSON
target, reads it as config and builds ``all``. Every shown command puts its targets before ``--configfile``."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHOWN = ["README.md", "docs/*.md", "config/README.md", "config/examples/*.yaml", "workflow/rules/*.smk"]


def _words_after_configfile(line):
    """The words of a snakemake command line after --configfile up to the next option, comment or quote."""
    m = re.search(r"--configfile((?:\s+[^\s#`'\"]+)+)", line)
    if not m:
        return []
    words = []
    for w in m.group(1).split():
        if w.startswith("-"):
            break
        words.append(w)
    return words


def test_shown_snakemake_commands_put_targets_before_configfile():
    bad = []
    for pattern in SHOWN:
        for path in sorted(ROOT.glob(pattern)):
            for k, line in enumerate(path.read_text().splitlines(), 1):
                if "snakemake" not in line or "--configfile" not in line:
                    continue
                words = _words_after_configfile(line)
                if any(not re.search(r"\.ya?ml$", w.rstrip(").,;:")) and w != "..." for w in words):
                    bad.append(f"{path.relative_to(ROOT)}:{k}: {line.strip()}")
    assert not bad, "a target after --configfile is read as a config file:\n" + "\n".join(bad)


def test_the_check_finds_a_target_after_configfile():
    assert _words_after_configfile("snakemake -j2 --configfile my_mix.yaml own_material") == ["my_mix.yaml",
                                                                                          "own_material"]
    assert _words_after_configfile("snakemake -j2 own_material --configfile a.yaml b.yaml  # c") == ["a.yaml",
                                                                                                  "b.yaml"]
