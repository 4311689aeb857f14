"""Rewrite the generated regions of the README and the documentation pages from their blocks.

Usage: python scripts/update_pages.py [--only NAME ...] [--check]

Each region ``<!-- generated: NAME -->`` ... ``<!-- /generated -->`` of README.md and docs/*.md is replaced by
the Markdown of ``tetherwing.reproduce.pages.BLOCKS[NAME]``. With --check nothing is written: the pages that
differ from their blocks are listed and the exit is 1 (tests/test_pages.py does the same).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tetherwing.io import atomic_write_text
import tetherwing.cli.page_blocks  # noqa: F401  (registers the blocks that show command output)
from tetherwing.reproduce.pages import BLOCKS, pages, regions, render

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", help="the blocks to recompute (default: every one the pages use)")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 where a page differs")
    args = parser.parse_args(argv)
    texts = {path: path.read_text(encoding="utf-8") for path in pages(ROOT)}
    used = sorted({name for text in texts.values() for name, _ in regions(text)})
    unknown = [name for name in used if name not in BLOCKS]
    if unknown:
        print(f"unknown generated blocks: {', '.join(unknown)}", file=sys.stderr)
        return 2
    wanted = args.only or used
    outputs = {name: BLOCKS[name]() for name in wanted}
    stale = []
    for path, text in texts.items():
        new = render(text, outputs)
        if new != text:
            stale.append(path)
            if not args.check:
                atomic_write_text(path, new)
    for path in stale:
        print(f"{'differs' if args.check else 'wrote'}: {path.relative_to(ROOT)}")
    return 1 if (args.check and stale) else 0


if __name__ == "__main__":
    sys.exit(main())
