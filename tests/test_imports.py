"""No import circles among the modules of vessel_sim and vessel_control, read statically (ast over
the .py files, nothing imported).

Counted: every import statement, at module level and inside functions and classes alike. An
import moved into a function still makes the two modules depend on each other; it only runs
later, so the circle works or fails by the order things run in.
Not counted: the import of a module's own parent packages (importing `a.b.c` runs `a/b/__init__`
first; a package whose `__init__` re-exports its modules would otherwise be a circle with each
of them), and modules named by strings (registry manifests' 'module:attribute' references,
importlib), which are data, not imports.
"""
import ast
import os
import subprocess
import sys
import textwrap

import pytest

SRC = os.path.join(os.path.dirname(__file__), '..', 'ros_ws', 'src')
PACKAGES = (os.path.join(SRC, 'vessel_sim', 'vessel_sim'),
            os.path.join(SRC, 'vessel_control', 'vessel_control'))


def modules(package_dirs):
    """{dotted module name: path} of every .py file under the package directories."""
    out = {}
    for top in package_dirs:
        parent = os.path.dirname(os.path.abspath(top))
        for folder, dirs, files in os.walk(top):
            dirs[:] = sorted(d for d in dirs if d != '__pycache__')
            for f in sorted(files):
                if f.endswith('.py'):
                    path = os.path.join(folder, f)
                    parts = os.path.relpath(path, parent)[:-3].split(os.sep)
                    if parts[-1] == '__init__':
                        parts = parts[:-1]
                    out['.'.join(parts)] = path
    return out


def imported(name, path, known):
    """The modules of `known` that the file of module `name` imports (anywhere in the file)."""
    package = name if path.endswith('__init__.py') else name.rpartition('.')[0]

    def nearest(dotted):     # `a.b.attr` -> `a.b`: the longest known module it names
        while dotted and dotted not in known:
            dotted = dotted.rpartition('.')[0]
        return dotted

    with open(path, encoding='utf-8') as f:
        tree = ast.parse(f.read(), path)
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(nearest(a.name) for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split('.')[:len(package.split('.')) - node.level + 1]
                source = '.'.join(base + ([node.module] if node.module else []))
            else:
                source = node.module
            for a in node.names:
                full = f'{source}.{a.name}'
                found.add(full if full in known else nearest(source))
    found.discard('')
    found.discard(name)
    return found


def import_graph(package_dirs):
    known = modules(package_dirs)
    return {name: imported(name, path, known) for name, path in known.items()}


def cycles(graph):
    """One circle ('a -> b -> a') per strongly connected group of two or more modules (Tarjan,
    iterative), sorted."""
    index, low, stack, on_stack, groups = {}, {}, [], set(), []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            v, children = work[-1]
            w = next(children, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                group = set()
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    group.add(w)
                    if w == v:
                        break
                if len(group) > 1:
                    groups.append(group)
    return sorted(_circle(graph, g) for g in groups)


def _circle(graph, group):
    """A shortest path from the group's first module back to itself, inside the group."""
    start = min(group)
    previous, frontier = {start: None}, [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(graph[v] & group):
                if w == start:
                    path = [v]
                    while previous[path[-1]] is not None:
                        path.append(previous[path[-1]])
                    return ' -> '.join(reversed(path)) + f' -> {start}'
                if w not in previous:
                    previous[w] = v
                    nxt.append(w)
        frontier = nxt
    raise AssertionError(f'no circle through {start}')


def test_the_packages_import_in_no_circle():
    graph = import_graph(PACKAGES)
    assert len(graph) > 100 and 'vessel_sim.models.jit' in graph
    assert 'vessel_sim.parameters' in graph['vessel_sim.models.base']
    assert cycles(graph) == []


def test_a_circle_through_a_function_level_import_is_found_and_named(tmp_path):
    pkg = tmp_path / 'pkg'
    (pkg / 'sub').mkdir(parents=True)
    for f, text in {'__init__.py': '', 'sub/__init__.py': '',
                    'a.py': 'from .sub import b\n',
                    'sub/b.py': 'def f():\n    from ..c import g\n',
                    'c.py': 'import pkg.a\ng = 1\n',
                    'd.py': 'from . import a\n'}.items():
        (pkg / f).write_text(text)
    assert cycles(import_graph([str(pkg)])) == ['pkg.a -> pkg.sub.b -> pkg.c -> pkg.a']


@pytest.mark.parametrize('home_writable', [True, False])
def test_a_read_only_tree_caches_compiled_code_in_the_user_cache_without_setting_the_variable(
        tmp_path, home_writable):
    """models/jit.py: beside the sources when it can, else $XDG_CACHE_HOME/vessel_sim/numba, else
    the temporary directory; chosen when a function is first cached, NUMBA_CACHE_DIR left alone.
    (A file named __pycache__ stands for a read-only tree: root may write anywhere.)"""
    src, cache, tmp = tmp_path / 'src', tmp_path / 'cache', tmp_path / 'tmp'
    src.mkdir()
    tmp.mkdir()
    (src / '__pycache__').write_text('')
    if not home_writable:
        cache.write_text('')
    (src / 'plus_one.py').write_text('from vessel_sim.models.jit import njit\n\n\n'
                                     '@njit\ndef plus_one(x):\n    return x + 1.0\n')
    env = {k: v for k, v in os.environ.items() if k != 'NUMBA_CACHE_DIR'}
    env.update(XDG_CACHE_HOME=str(cache), TMPDIR=str(tmp),
               PYTHONPATH=os.pathsep.join([str(src), env.get('PYTHONPATH', '')]))
    code = textwrap.dedent("""
        import os
        import plus_one
        assert plus_one.plus_one(1.0) == 2.0
        assert 'NUMBA_CACHE_DIR' not in os.environ
    """)
    subprocess.run([sys.executable, '-c', code], env=env, check=True)
    where = (cache / 'vessel_sim' / 'numba' if home_writable
             else tmp / f'vessel_sim-numba-{os.getuid()}')
    assert [p.name.split('-')[0] for p in where.rglob('*.nbi')] == ['plus_one.plus_one']


def test_importing_every_module_changes_neither_the_environment_nor_the_plot_backend():
    """No side effects at import: after importing every module of both packages (in a fresh
    process) os.environ is as it was and matplotlib has chosen no backend."""
    names = sorted(m for m in modules(PACKAGES) if not m.endswith('__main__'))
    code = textwrap.dedent(f"""
        import importlib, os
        before = dict(os.environ)
        for name in {names!r}:
            importlib.import_module(name)
        changed = sorted(set(os.environ.items()) ^ set(before.items()))
        assert not changed, changed
        import matplotlib
        assert matplotlib.rcParams._get_backend_or_none() is None, matplotlib.get_backend()
    """)
    subprocess.run([sys.executable, '-c', code], check=True)
