"""The log of a rule script: the body's expected failures as one line (``fail_cleanly``),
its logging records and warnings in the rule's ``log[0]``. Scripts import it as a sibling
module (Snakemake puts the scripts folder on the path)."""

import logging
import os
from collections.abc import Iterator
from contextlib import contextmanager

from stf.run.lammps import fail_cleanly


@contextmanager
def logged(log_file: str | os.PathLike[str]) -> Iterator[None]:
    """Run the body under ``fail_cleanly(log_file)`` with INFO records and warnings going to
    ``log_file`` (message only)."""
    with fail_cleanly(log_file):
        logging.basicConfig(filename=log_file, level=logging.INFO, format="%(message)s")
        logging.captureWarnings(True)
        yield
