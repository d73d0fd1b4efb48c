# Sourced by the scripts: the workspace overlay on top of the venv's ROS wheels.
# Discovery stays on this host unless the user says otherwise (see README "Several machines").
_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The ROS wheels' libraries on the loader's path, as their bootstrapper
# (site-packages/ros_wheels_bootstrapper) sets it: without this, each Python started from here
# would first start itself again with it (about 20 ms each).
if [ -z "${_ROS_WHEELS_BOOTSTRAP_COMPLETE:-}" ]; then
  _libs=("$_root"/.venv/lib/python3*/site-packages/ros_*.libs)
  if [ -d "${_libs[0]}" ]; then
    LD_LIBRARY_PATH="$_root/.venv/lib:$(IFS=:; echo "${_libs[*]}")${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    export LD_LIBRARY_PATH _ROS_WHEELS_BOOTSTRAP_COMPLETE=1
  fi
  unset _libs
fi
export AMENT_PREFIX_PATH="$_root/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# shellcheck disable=SC1091
source "$_root/ros_ws/install/setup.bash"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export PATH="$_root/.venv/bin:$PATH"
unset _root
