"""Where the package's data files are: ``config/`` of the source tree, else the installed
share directory (``share/cpg_ros/config``, found through the ament index)."""

from pathlib import Path

from cpg_ros.errors import CpgError


def config_path(*parts, kind='file'):
    """The path of ``config/<parts>`` (``kind`` 'file' or 'dir'); ``CpgError`` naming the
    places looked at if neither has it."""
    here = Path(__file__).resolve().parent.parent / 'config' / Path(*parts)
    found = here.is_file() if kind == 'file' else here.is_dir()
    if found:
        return here
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('cpg_ros')) / 'config' / Path(*parts)
        if share.is_file() if kind == 'file' else share.is_dir():
            return share
    except Exception:  # noqa: BLE001 - no ament index: fall through to the error below
        pass
    raise CpgError(f'cannot find config/{"/".join(parts)} of cpg_ros (looked at {here} and '
                   'the ament index share directory of cpg_ros)')
