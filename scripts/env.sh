# Sourced by the scripts: the workspace overlay on top of the venv's ROS wheels.
# Discovery stays on this host unless the user says otherwise (see README "Several machines").
_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export AMENT_PREFIX_PATH="$_root/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# shellcheck disable=SC1091
source "$_root/ros_ws/install/setup.bash"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
# Synchronous publishing: a writer's sample is on the wire when publish() returns, so the
# samples of one plant step reach a controller before that step's /clock (Fast DDS's default
# asynchronous mode hands each writer's data to its own thread and can reorder them).
export RMW_FASTRTPS_PUBLICATION_MODE="${RMW_FASTRTPS_PUBLICATION_MODE:-SYNCHRONOUS}"
export PATH="$_root/.venv/bin:$PATH"
unset _root
