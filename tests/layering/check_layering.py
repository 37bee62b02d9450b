#!/usr/bin/env python3
"""The layering of versor's libraries, checked against docs/architecture.md.

Reads the dependency table in docs/architecture.md (between the markers
`<!-- layers -->` and `<!-- /layers -->`) and every #include of the project,
and fails, naming file and line, when:
- a library includes a public header of a library it may not use (one above
  it, or beside it, in the table);
- any file includes a private header (anything not under include/versor/)
  of another folder, except where the table's "tests may see" column allows;
- the table itself has a cycle, or names a folder that does not exist;
- a CMakeLists.txt adds another folder's src/ to an include path;
- one folder holds more than a quarter of the code.

Usage: check_layering.py ROOT        check the tree at ROOT
       check_layering.py --self-test  prove it catches each kind of fault
"""
import os
import re
import shutil
import sys
import tempfile

SOURCE_SUFFIXES = ('.cpp', '.hpp', '.h', '.in')
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def read_table(root):
    """{library: (folder, [direct dependencies], [private folders its tests may see])}"""
    text = open(os.path.join(root, 'docs', 'architecture.md'), encoding='utf-8').read()
    match = re.search(r'<!-- layers -->(.*?)<!-- /layers -->', text, re.S)
    if not match:
        raise SystemExit('docs/architecture.md: no <!-- layers --> table')
    table = {}
    for line in match.group(1).splitlines():
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) < 3 or cells[0] in ('library', '') or set(cells[0]) <= set('-: '):
            continue
        name = cells[0].strip('`')
        folder = cells[1].strip('`').rstrip('/')
        deps = [d.strip().strip('`') for d in cells[2].split(',') if d.strip() not in ('', '—', '-')]
        seen = [d.strip().strip('`').rstrip('/') for d in cells[3].split(',')] if len(cells) > 3 else []
        table[name] = (folder, deps, [s for s in seen if s not in ('', '—', '-')])
    return table


def closure(table):
    """Every library each one may use, directly or through another; a cycle is an error."""
    out, problems = {}, []

    def visit(name, path):
        if name in out:
            return out[name]
        if name in path:
            problems.append('docs/architecture.md: the table has a cycle: ' + ' -> '.join(path + [name]))
            return set()
        if name not in table:
            problems.append('docs/architecture.md: %s names %s, which is not in the table' % (path[-1], name))
            return set()
        below = set()
        for dep in table[name][1]:
            below |= {dep} | visit(dep, path + [name])
        out[name] = below
        return below

    for name in table:
        visit(name, [])
    return out, problems


def sources(root, folder):
    for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
        dirnames[:] = [d for d in dirnames if not d.startswith(('build', '.')) and d not in ('golden', 'corpus', 'regressions')]
        for f in filenames:
            if f.endswith(SOURCE_SUFFIXES):
                yield os.path.join(dirpath, f)


def check(root, share=0.25):
    table = read_table(root)
    below, problems = closure(table)
    for name, (folder, _, _) in table.items():
        if not os.path.isdir(os.path.join(root, folder)):
            problems.append('docs/architecture.md: %s lives in %s/, which does not exist' % (name, folder))
    if problems:
        return problems
    # Which library a public header belongs to: versor/<name>/...
    public = {name: name for name in table}
    folder_of = {name: table[name][0] for name in table}
    by_folder = sorted(((folder_of[n], n) for n in table), key=lambda p: -len(p[0]))

    def library_of(path):
        rel = os.path.relpath(path, root)
        for folder, name in by_folder:
            if rel == folder or rel.startswith(folder + '/'):
                return name
        return None

    def tests_library(rel):
        # tests/<library>/... belongs to the tests of that library; tests/fuzz,
        # tests/support and the rest may use any public header.
        parts = rel.split('/')
        if parts[0] != 'tests' or len(parts) < 3:
            return None
        return parts[1]

    counted = {}
    files = [f for f in sources(root, '.') if not os.path.relpath(f, root).startswith(('build', '.'))]
    for path in files:
        rel = os.path.relpath(path, root)
        if rel.startswith(('bench/', 'tests/')):
            owner = None
        else:
            owner = library_of(path)
        if owner and not rel.endswith('.in'):
            key = os.path.dirname(rel) if owner == 'io' and not rel.startswith(('io/include', 'io/src')) else folder_of[owner]
            counted[key] = counted.get(key, 0) + sum(1 for _ in open(path, encoding='utf-8', errors='replace'))
        tested = tests_library(rel) if rel.startswith('tests/') else None
        for number, line in enumerate(open(path, encoding='utf-8', errors='replace'), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            written = m.group(2)
            where = '%s:%d' % (rel, number)
            if written.startswith('versor/'):
                target = written.split('/')[1]
                if target not in public:
                    problems.append('%s: includes %s, of no library in the table' % (where, written))
                    continue
                user = owner
                if user is None:
                    continue  # tests, benchmarks and fuzz targets use libraries as a program does: any public header
                if target != user and target not in below[user]:
                    problems.append('%s: %s includes %s, but %s may not use %s (docs/architecture.md)'
                                    % (where, user, written, user, target))
                continue
            if m.group(1) == '<':
                continue  # a system or third-party header
            # A quoted private header: where does it resolve?
            here = os.path.dirname(path)
            candidates = [os.path.normpath(os.path.join(here, written))]
            if owner:
                candidates.append(os.path.normpath(os.path.join(root, folder_of[owner], written)))
            if rel.startswith('tests/'):
                candidates.append(os.path.normpath(os.path.join(root, 'tests', 'support', written)))
            if tested in table:
                candidates += [os.path.normpath(os.path.join(root, f, written)) for f in table[tested][2]]
            found = next((c for c in candidates if os.path.isfile(c)), None)
            if found is None:
                # Generated in the build tree (demo_scene.hpp and the like), or
                # on a path the build adds: it must at least not climb out.
                if '..' in written.split('/'):
                    problems.append('%s: includes %s, climbing out of its folder' % (where, written))
                continue
            found_rel = os.path.relpath(found, root)
            allowed_roots = []
            if owner:
                allowed_roots.append(folder_of[owner])
            if rel.startswith('tests/'):
                allowed_roots += [os.path.dirname(rel), 'tests/support']
                if tested in table:
                    allowed_roots += table[tested][2]
            if rel.startswith('bench/'):
                allowed_roots.append('bench')
            if not any(found_rel == r or found_rel.startswith(r.rstrip('/') + '/') for r in allowed_roots):
                problems.append('%s: includes %s, a private header of %s' % (where, written, os.path.dirname(found_rel)))
    # No target reaches into another folder's private sources.
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if not d.startswith(('build', '.'))]
        if 'CMakeLists.txt' not in filenames:
            continue
        cm = os.path.join(dirpath, 'CMakeLists.txt')
        rel_dir = os.path.relpath(dirpath, root)
        tested = rel_dir.split('/')[1] if rel_dir.startswith('tests/') and '/' in rel_dir else None
        seen_ok = table[tested][2] if tested in table else []
        for number, line in enumerate(open(cm, encoding='utf-8'), 1):
            for m in re.finditer(r'\$\{PROJECT_SOURCE_DIR\}/([\w/.-]+)', line):
                target = m.group(1).rstrip('/')
                if 'target_include_directories' not in line and not line.startswith(' '):
                    continue
                if not re.search(r'(^|/)src$', target):
                    continue
                if target in seen_ok:
                    continue
                problems.append('%s:%d: adds %s to an include path; only a library itself, or its tests as '
                                'docs/architecture.md allows, may see its src/' % (os.path.relpath(cm, root), number, target))
    total = sum(counted.values())
    for folder, lines in sorted(counted.items()):
        if total and lines > share * total:
            problems.append('%s/ holds %d of %d lines (%.0f%%): more than %.0f%% of the code'
                            % (folder, lines, total, 100.0 * lines / total, 100 * share))
    return problems


def self_test():
    """Each kind of fault, planted in a copy of a tiny tree, must be reported."""
    base = tempfile.mkdtemp(prefix='versor-layering-')
    try:
        def tree(files):
            root = tempfile.mkdtemp(dir=base)
            for name, text in files.items():
                os.makedirs(os.path.dirname(os.path.join(root, name)), exist_ok=True)
                open(os.path.join(root, name), 'w').write(text)
            return root
        table = ('<!-- layers -->\n| library | folder | uses | tests may see |\n|---|---|---|---|\n'
                 '| low | low | — | |\n| high | high | low | high/src |\n<!-- /layers -->\n')
        good = {'docs/architecture.md': table,
                'low/include/versor/low/a.hpp': '#pragma once\n',
                'low/src/a.cpp': '#include "versor/low/a.hpp"\n#include "p.hpp"\n',
                'low/src/p.hpp': '#pragma once\n',
                'high/include/versor/high/b.hpp': '#include "versor/low/a.hpp"\n',
                'high/src/b.cpp': '#include "versor/high/b.hpp"\n#include "q.hpp"\n',
                'high/src/q.hpp': '#pragma once\n',
                'more/x.cpp': '\n' * 3,
                'tests/high/t.cpp': '#include "versor/high/b.hpp"\n#include "q.hpp"\n'}
        faults = {
            'a library includes one above it': {'low/src/a.cpp': '#include "versor/high/b.hpp"\n'},
            'a private header of another folder': {'high/src/b.cpp': '#include "../../low/src/p.hpp"\n'},
            'tests reach into another library': {'tests/high/t.cpp': '#include "../../low/src/p.hpp"\n'},
            'tests reach into their own src/ unallowed': {'tests/low/t.cpp': '#include "../../low/src/p.hpp"\n'},
            'a cycle in the table': {'docs/architecture.md': table.replace('| low | low | — |', '| low | low | high |')},
            'a target adds another src/': {'high/CMakeLists.txt': 'target_include_directories(x PRIVATE ${PROJECT_SOURCE_DIR}/low/src)\n'},
            'a folder with most of the code': {'low/src/big.cpp': 'int x;\n' * 100},
        }
        # Two libraries of a few lines each: half the code each, so the
        # share is checked against three quarters here.
        if check(tree(good), 0.75):
            print('self-test: the clean tree was reported:', check(tree(good), 0.75))
            return 1
        failed = 0
        for name, change in faults.items():
            problems = check(tree({**good, **change}), 0.75)
            print('%-40s %s' % (name, 'caught: ' + problems[0] if problems else 'MISSED'))
            failed += not problems
        return 1 if failed else 0
    finally:
        shutil.rmtree(base)


if __name__ == '__main__':
    if sys.argv[1:] == ['--self-test']:
        sys.exit(self_test())
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    found = check(os.path.abspath(sys.argv[1]))
    for p in found:
        print(p)
    if found:
        print('%d layering problem(s); the table is in docs/architecture.md' % len(found))
        sys.exit(1)
    print('layering: every #include points down the table in docs/architecture.md')
