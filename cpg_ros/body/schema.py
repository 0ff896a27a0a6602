"""The robot profile's error type, below the profile and the segmented bodies alike."""

from cpg_ros.errors import CpgError


class ProfileError(CpgError, ValueError):
    """A robot profile that cannot be used; the message names the file, field and value."""
