"""The repository stands alone: no tracked file names a path outside it, and every cited docs
page and heading exists. Pure Python, no ROS.

The files are those `git ls-files` lists from the repository root (found from this file's
place), read as UTF-8 text; binary files are skipped.

- Paths outside the repository: the absolute paths of a build machine (its work, home and root
  directories, and /opt, where the wheels were built) and the model notes the documentation was
  written from (the sibling `shared` checkout and its `models` notes). /tmp is not flagged:
  scripts take scratch space there (`mktemp`), and it names nothing a clone lacks. The one
  allowed occurrence is scripts/setup rewriting the build path that the wheels' CMake files
  carry; ALLOWED names it by file and pattern, so the same path anywhere else fails.
- Docs: every `docs/<page>.md` or `docs/<page>.md#<anchor>` cited in any tracked file, and every
  relative link of a tracked Markdown file (`[text](<page>.md#<anchor>)`, `[text](#<anchor>)`),
  must name an existing file and, with an anchor, the GitHub slug of one of the page's headings
  (lower case, spaces to hyphens, punctuation dropped; a repeated heading gets -1, -2, ...).

The patterns below are written so that this file does not name the paths it looks for.
"""
import os
import re
import subprocess

import pytest

from vessel_sim import registry

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))

# A build machine's absolute directories (not inside a longer path or a URL), the model notes'
# checkout beside the repository, and the notes themselves.
OUTSIDE = re.compile(r'(?<![\w.-])/(?:work|home|root|Users|opt)/|\.\./shared\b|\bshared/model[s]\b')

# (file, pattern): the only places where an OUTSIDE match is allowed. scripts/setup rewrites the
# absolute build path the manylinux wheels leave in their CMake files to this environment's.
ALLOWED = (
    ('scripts/setup', re.compile(r'/op[t]/python/cp311-cp311')),
)

# docs/<page>.md[#anchor] as a path from the repository root (not inside a longer path).
CITATION = re.compile(r'(?<![\w./-])docs/([\w.-]+?)\.md(?:#([\w-]*))?')
# [text](target) and ![alt](target), with an optional "title".
LINK = re.compile(r'!?\[[^\]]*\]\(\s*([^)\s]+)(?:\s+"[^"]*")?\s*\)')
SCHEME = re.compile(r'^[A-Za-z][A-Za-z0-9+.-]*:')
FENCE = re.compile(r'^\s{0,3}(`{3,}|~{3,})')
HEADING = re.compile(r'^\s{0,3}(#{1,6})\s+(.*?)\s*(?:\s#+)?\s*$')


def tracked_files():
    try:
        out = subprocess.run(['git', 'ls-files', '-z'], cwd=ROOT, capture_output=True,
                             check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        pytest.skip(f'not a git checkout ({e})')
    return sorted(p for p in out.decode('utf-8').split('\0') if p)


def read_text(rel):
    """The file's text, or None for a binary, undecodable or missing file."""
    try:
        with open(os.path.join(ROOT, rel), 'rb') as f:
            data = f.read()
    except OSError:
        return None
    if b'\0' in data:
        return None
    try:
        return data.decode('utf-8')
    except UnicodeDecodeError:
        return None


@pytest.fixture(scope='module')
def texts():
    out = {}
    for rel in tracked_files():
        text = read_text(rel)
        if text is not None:
            out[rel] = text
    return out


def outside_paths(rel, text, allowed=ALLOWED):
    """[(line number, line)] of the lines of `rel` naming a path outside the repository."""
    found = []
    patterns = [p for name, p in allowed if name == rel]
    for n, line in enumerate(text.splitlines(), 1):
        spans = [m.span() for p in patterns for m in p.finditer(line)]
        for m in OUTSIDE.finditer(line):
            if not any(a <= m.start() < b for a, b in spans):
                found.append((n, line.strip()))
                break
    return found


def github_slug(heading):
    """The anchor GitHub gives a heading: link and image text kept, HTML tags and Markdown
    punctuation dropped, lower case, spaces to hyphens."""
    text = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', heading)
    text = re.sub(r'<[^>]*>', '', text)
    text = re.sub(r'[^\w\- ]', '', text.strip().lower())
    return text.replace(' ', '-')


def heading_anchors(text):
    """The anchors of a Markdown page's headings (fenced code skipped, repeats numbered)."""
    anchors, seen, fence = set(), {}, None
    for line in text.splitlines():
        f = FENCE.match(line)
        if f:
            if fence is None:
                fence = f.group(1)[0]
            elif f.group(1)[0] == fence:
                fence = None
            continue
        if fence is not None:
            continue
        h = HEADING.match(line)
        if h:
            slug = github_slug(h.group(2))
            count = seen.get(slug, 0)
            seen[slug] = count + 1
            anchors.add(slug if count == 0 else f'{slug}-{count}')
    return anchors


def dead_references(rel, text, texts, tracked):
    """[(line number, reference, why)] of the docs citations and relative Markdown links of
    `rel` whose file or heading does not exist. `texts` maps tracked paths to their text,
    `tracked` is the set of tracked paths."""
    cache = {}

    def anchors_of(path):
        if path not in cache:
            cache[path] = heading_anchors(texts.get(path, ''))
        return cache[path]

    def check(path, anchor):
        if path not in tracked:
            return 'no such file'
        if anchor is not None and anchor not in anchors_of(path):
            return f'{path} has no heading with anchor #{anchor}'
        return None

    dead = []
    directories = {os.path.dirname(p) for p in tracked}
    for n, line in enumerate(text.splitlines(), 1):
        for m in CITATION.finditer(line):
            why = check(f'docs/{m.group(1)}.md', m.group(2))
            if why:
                dead.append((n, m.group(0), why))
        if not rel.endswith('.md'):
            continue
        for m in LINK.finditer(line):
            target = m.group(1)
            if SCHEME.match(target) or target.startswith(('/', '<')):
                continue
            path, _, anchor = target.partition('#')
            anchor = anchor if '#' in target else None
            if not path:
                path = rel
            else:
                path = os.path.normpath(os.path.join(os.path.dirname(rel), path))
                if path in directories or path.rstrip('/') in directories:
                    continue
            why = check(path, anchor if path.endswith('.md') else None)
            if why:
                dead.append((n, target, why))
    return dead


def test_no_tracked_file_names_a_path_outside_the_repository(texts):
    found = [f'{rel}:{n}: {line}' for rel, text in texts.items()
             for n, line in outside_paths(rel, text)]
    assert not found, ('paths outside the repository (a clone does not have them):\n'
                       + '\n'.join(found))


def test_every_allowed_outside_path_is_still_there(texts):
    # An allow-list entry that no longer matches is stale: drop it rather than keep a blank
    # exception for its file.
    for rel, pattern in ALLOWED:
        assert rel in texts and pattern.search(texts[rel]), f'{rel}: {pattern.pattern} unused'


def test_every_docs_citation_and_markdown_link_resolves(texts):
    tracked = set(texts) | set(tracked_files())
    dead = [f'{rel}:{n}: {ref} ({why})' for rel, text in texts.items()
            for n, ref, why in dead_references(rel, text, texts, tracked)]
    assert not dead, 'dead docs citations or links:\n' + '\n'.join(dead)


def test_the_docs_pages_are_there(texts):
    for page in ['docs/README.md', 'docs/lockstep.md', 'docs/frames-and-units.md'] + \
            [m.docs for m in registry.vessels().values() if m.docs.startswith('docs/')]:
        assert page in texts, page


# ---- the checks themselves catch what they are for -----------------------------------------

def test_slugs_follow_githubs_rule():
    assert github_slug('Choices where the source is lost') == 'choices-where-the-source-is-lost'
    assert github_slug('Frames, signs and units') == 'frames-signs-and-units'
    assert github_slug('What "trimmed" means for this boat') == 'what-trimmed-means-for-this-boat'
    assert github_slug('Results (settled steps)') == 'results-settled-steps'
    assert github_slug('nagara1974 mode') == 'nagara1974-mode'
    assert github_slug('Plant: `ros2 run vessel_sim plant`') == 'plant-ros2-run-vessel_sim-plant'
    page = '# Page\n## Scenarios\n```\n# not a heading\n```\n## Scenarios\n'
    assert heading_anchors(page) == {'page', 'scenarios', 'scenarios-1'}


def test_an_outside_path_is_reported_with_its_line():
    home = '/' + 'home' + '/someone/notes.md'
    text = f'fine\nsee {home}\n'
    assert outside_paths('any/file.py', text) == [(2, f'see {home}')]
    notes = '..' + '/shared/' + 'models/rov.md'
    assert outside_paths('any/file.py', f'# from {notes}\n') == [(1, f'# from {notes}')]
    build = '/' + 'opt/python/cp311-cp311/include'
    assert outside_paths('scripts/setup', f's|{build}|x|\n') == []
    assert outside_paths('scripts/other', f's|{build}|x|\n') == [(1, f's|{build}|x|')]
    # not outside: a path inside a longer one, a URL, scratch space
    assert outside_paths('f', 'ros_ws/' + 'home/x https://example.org/' + 'home/ /tmp/x\n') == []


def test_a_dead_anchor_or_page_is_reported():
    texts = {'docs/rov.md': '# Inspection ROV\n## Control law\n', 'README.md': ''}
    tracked = set(texts)
    # split so that the scan of this file does not find them
    no_heading, no_page = 'docs' + '/rov.md#no-such-heading', 'docs' + '/nowhere.md#x'
    text = (f'docs/rov.md#control-law docs/rov.md {no_heading} {no_page}\n'
            '[a](rov.md#control-law) [b](rov.md#gone) [c](#control-law)\n')
    dead = dead_references('docs/rov.md', text, texts, tracked)
    assert [(n, ref) for n, ref, _ in dead] == [(1, no_heading), (1, no_page), (2, 'rov.md#gone')]
    assert dead_references('tests/x.py', '[b](rov.md#gone)\n', texts, tracked) == []
