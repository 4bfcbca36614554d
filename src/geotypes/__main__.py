"""``python -m geotypes``: what is installed (see ``geotypes.info``)."""

from geotypes._cli import run
from geotypes._info import info

run(info)
