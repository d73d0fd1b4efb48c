"""What keeps a short scripts/run short: the runner's processes wake it at their exit (no poll),
its shutdown signals each once and kills the one that ignores it, the summary's imports wait for
the plant to be up, and the set-up leaves the packages' bytecode and the wheels' library path
in place (tools/run.py, tools/progress.py, scripts/setup, scripts/env.sh)."""
import importlib.util
import os
import queue
import signal
import struct
import subprocess
import sys
import time
from types import SimpleNamespace

import pytest

from vessel_sim.tools import run as run_tool
from vessel_sim.tools.progress import watch_ticks

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PACKAGES = [os.path.join(ROOT, 'ros_ws', 'src', 'vessel_sim', 'vessel_sim'),
            os.path.join(ROOT, 'ros_ws', 'src', 'vessel_control', 'vessel_control')]


class Executor:
    """An executor whose spin_once waits for a task up to its timeout, and records which."""

    def __init__(self):
        self.tasks = queue.Queue()
        self.woken = []

    def create_task(self, fn):
        self.tasks.put(fn)

    def spin_once(self, timeout_sec=None):
        try:
            self.tasks.get(timeout=timeout_sec)()
            self.woken.append(True)
        except queue.Empty:
            self.woken.append(False)


@pytest.fixture
def graph(tmp_path, monkeypatch):
    """A Graph whose 'executables' are Python snippets: start(label, code)."""
    monkeypatch.setattr(run_tool, 'executable_path', lambda package, executable: sys.executable)
    (tmp_path / 'logs').mkdir()
    g = run_tool.Graph(str(tmp_path))
    start = g.start
    g.start = lambda label, code: start(label, 'pkg', 'exe', ['-c', code])
    yield g
    g.stop(timeout=5.0)


def test_a_process_exit_wakes_the_spin(graph):
    proc = graph.start('plant', 'import time; time.sleep(0.5)')
    executor = Executor()
    graph.spin(executor, proc)
    assert proc.returncode == 0
    assert executor.woken and all(executor.woken), 'a spin_once ran to its timeout'


def test_another_process_failing_ends_the_spin(graph):
    plant = graph.start('plant', 'import time; time.sleep(60)')
    graph.start('controllers', 'import sys, time; time.sleep(0.3); sys.exit(3)')
    executor = Executor()
    graph.spin(executor, plant)
    assert plant.poll() is None
    assert graph.failed() == [('controllers', 3)]
    assert all(executor.woken)


def test_stop_interrupts_each_once_and_kills_what_ignores_it(graph, tmp_path):
    polite = graph.start('polite', 'import time; time.sleep(60)')
    stubborn = graph.start('stubborn', 'import signal, time\n'
                           'signal.signal(signal.SIGINT, signal.SIG_IGN)\n'
                           'print("SIGINT", "ignored", flush=True)\n'
                           'time.sleep(60)')
    deadline = time.monotonic() + 30
    while 'SIGINT ignored' not in (tmp_path / 'logs' / 'stubborn.log').read_text():
        assert time.monotonic() < deadline and stubborn.poll() is None
        time.sleep(0.05)
    graph.interrupt()
    graph.interrupt()                       # no second SIGINT to a process shutting down
    assert graph._interrupted == {polite.pid, stubborn.pid}
    graph.stop(timeout=1.0)
    assert polite.returncode not in (None, -signal.SIGKILL)     # ended by the interrupt
    assert stubborn.returncode == -signal.SIGKILL
    assert all(log.closed for _, _, log in graph.procs)


def test_the_plant_is_up_at_its_first_announcement_and_only_then():
    """watch_ticks calls `heard` once, at the first coordinator announcement, before any tick;
    the others' announcements do not count."""
    callbacks, calls, ticks = [], [], []

    class Node:
        def create_subscription(self, msg_type, topic, callback, qos):
            callbacks.append(callback)

    class Progress:
        def update(self, t):
            ticks.append(t)

    watch_ticks(Node(), ['/rov'], Progress(), heard=lambda: calls.append(len(ticks)))
    announce, = callbacks
    announce(SimpleNamespace(coordinator=False, stamp_ns=-1))
    assert calls == []
    announce(SimpleNamespace(coordinator=True, stamp_ns=-1))
    announce(SimpleNamespace(coordinator=True, stamp_ns=0))
    announce(SimpleNamespace(coordinator=True, stamp_ns=10_000_000))
    assert calls == [0]
    assert ticks == [0.0, 0.01]


def _pyc_is_current(path):
    """The .pyc beside `path` exists and was compiled from its present text (mtime and size,
    how Python validates it)."""
    pyc = importlib.util.cache_from_source(path)
    if not os.path.exists(pyc):
        return False
    with open(pyc, 'rb') as f:
        header = f.read(16)
    flags, mtime, size = struct.unpack('<III', header[4:16])
    st = os.stat(path)
    return (header[:4] == importlib.util.MAGIC_NUMBER and flags == 0
            and mtime == int(st.st_mtime) & 0xFFFFFFFF and size == st.st_size & 0xFFFFFFFF)


def test_setup_leaves_the_packages_bytecode():
    stale = [os.path.relpath(os.path.join(d, f), ROOT)
             for package in PACKAGES for d, _, files in os.walk(package)
             if '__pycache__' not in d for f in files
             if f.endswith('.py') and not _pyc_is_current(os.path.join(d, f))]
    assert stale == [], 'no current bytecode (scripts/setup writes it): ' + ', '.join(stale[:5])


def test_env_sh_gives_python_the_ros_libraries_without_a_restart():
    """env.sh sets the bootstrapper's guard itself (so no Python restarts), and the library path
    it sets is enough for rclpy and the workspace's messages."""
    env = {k: v for k, v in os.environ.items()
           if k not in ('LD_LIBRARY_PATH', '_ROS_WHEELS_BOOTSTRAP_COMPLETE')}
    script = ('source scripts/env.sh && echo "${_ROS_WHEELS_BOOTSTRAP_COMPLETE:-unset}" && '
              'python -c "import rclpy, vessel_msgs.msg; print(\'imported\')"')
    proc = subprocess.run(['bash', '-c', script], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.split() == ['1', 'imported']
