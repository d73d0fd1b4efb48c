"""`ros2 run PKG EXE [args]` without ros2cli: the same lookup, for machines with only the wheels.

ros2cli's `ros2 run` finds the package prefix in the ament index (the first prefix on
AMENT_PREFIX_PATH with share/ament_index/resource_index/packages/PKG) and runs
<prefix>/lib/PKG/EXE. This does exactly that, then exec()s it with the remaining arguments.
"""
import os
import sys


def package_prefix(package):
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix and os.path.isfile(os.path.join(prefix, 'share', 'ament_index',
                                                  'resource_index', 'packages', package)):
            return prefix
    raise LookupError(f"package '{package}' not found (is the workspace sourced? "
                      "source ros_ws/install/setup.bash)")


def executable_path(package, executable):
    path = os.path.join(package_prefix(package), 'lib', package, executable)
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        raise LookupError(f"no executable '{executable}' in package '{package}' ({path})")
    return path


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2:
        print('usage: ros2run PKG EXECUTABLE [ARGS...]', file=sys.stderr)
        return 2
    try:
        path = executable_path(argv[0], argv[1])
    except LookupError as e:
        print(f'ros2run: {e}', file=sys.stderr)
        return 1
    os.execv(path, [path] + argv[2:])


if __name__ == '__main__':
    sys.exit(main())
