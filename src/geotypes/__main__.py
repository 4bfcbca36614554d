"""``python -m geotypes``: what is installed (see ``geotypes.info``)."""

from geotypes._info import info

info()
