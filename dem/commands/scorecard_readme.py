"""The README's scorecard summary from a reproduction's scorecard.

``python -m dem scorecard-readme --csv results/scorecard.csv --readme README.md`` (``make readme``) replaces
what lies between README.md's ``<!-- scorecard-summary -->`` markers with the summary of the CSV
(:func:`dem.scorecard.readme_block`: the status counts per chapter and a link to the full scorecard); the
rest of the file is kept as it is. Run it after a complete ``make reproduce``.
"""
from __future__ import annotations

from pathlib import Path

from dem.errors import ConfigError
from dem.io import atomic_path
from dem.scorecard import read_csv, readme_block, replace_block


def add_arguments(parser):
    parser.add_argument("--csv", default="results/scorecard.csv", help="the scorecard (python -m dem scorecard)")
    parser.add_argument("--readme", default="README.md", help="the file whose marked block is replaced")
    parser.add_argument("--link", default="results/scorecard.md", help="where the summary points for every row")


def main(args) -> int:
    readme = Path(args.readme)
    if not readme.is_file():
        raise ConfigError(f"--readme {args.readme!r}: no such file")
    text = replace_block(readme.read_text(), readme_block(read_csv(args.csv), full=args.link))
    with atomic_path(readme) as tmp:
        Path(tmp).write_text(text)
    print(f"{readme}: scorecard summary from {args.csv}")
    return 0
