"""The package's data files: where ``config/`` is (the source tree's, else the installed
share directory ``share/cpg_ros/config``, found through the ament index), and reading a
YAML data file with errors that name the file and the place."""

from pathlib import Path

import yaml

from cpg_ros.errors import CpgError

# libyaml's safe loader where PyYAML has it (the same documents, 10 x faster: a node's start)
SAFE_LOADER = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)


def read_yaml(path, error=CpgError):
    """The document of the YAML file ``path``; ``error`` (a ``CpgError`` type) naming the
    file, and the line and column of a syntax error, if it cannot be read."""
    try:
        with open(path, encoding='utf-8') as fh:
            return yaml.load(fh, Loader=SAFE_LOADER)
    except OSError as exc:
        raise error(f'{path}: cannot read: {exc.strerror or exc}') from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, 'problem_mark', None)
        at = f' at line {mark.line + 1}, column {mark.column + 1}' if mark else ''
        raise error(f'{path}: malformed YAML{at}: '
                    f'{getattr(exc, "problem", None) or exc}') from None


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
