"""The package's own error type: what ``cpg`` and the nodes turn into a one-line message.

Every error that a user can cause (a bad file, an unknown name, a search that finds
nothing) derives from ``CpgError``; anything else is a bug and keeps its traceback.
"""


class CpgError(Exception):
    """A user-facing error; its message names the offending value."""
