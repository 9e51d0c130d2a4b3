#!/usr/bin/env python3
"""The import circles between the files of a Rust crate: `python3 .ci/import_circles.py SRC`.

Reads the paths `crate::...` and `super::...` in each file's code (use lines and paths written
inline; comments and the `#[cfg(test)]` module left out, or kept with `--with-tests`),
resolves each to the deepest file it names, and prints the strongly connected groups of files
and every simple circle in them. Exits 1 when there is one."""
import os, re, sys

root = sys.argv[1]  # the crate's source folder (src, codegen/src)
files = []
for d, _, fs in os.walk(root):
    for f in fs:
        if f.endswith('.rs'):
            files.append(os.path.relpath(os.path.join(d, f), root))

def module_of(rel):
    p = rel[:-3].split('/')
    if p[-1] in ('mod', 'lib', 'main'):
        p = p[:-1]
    return p

def file_of(mod):
    if not mod:
        return 'lib.rs'
    a = '/'.join(mod) + '.rs'
    b = '/'.join(mod) + '/mod.rs'
    if a in fileset: return a
    if b in fileset: return b
    return None

fileset = set(files)

def expand(tree):
    """Paths of a use tree (`a::{b, c::{d}}`) as lists of segments."""
    tree = tree.strip()
    out = []
    depth = 0; i = 0
    # split top-level by '::' until '{'
    m = tree.find('{')
    if m < 0:
        return [[s.strip() for s in tree.split('::') if s.strip()]]
    prefix = [s.strip() for s in tree[:m].split('::') if s.strip()]
    inner = tree[m+1:tree.rfind('}')]
    parts = []; depth = 0; cur = ''
    for ch in inner:
        if ch == '{': depth += 1
        if ch == '}': depth -= 1
        if ch == ',' and depth == 0:
            parts.append(cur); cur = ''
        else:
            cur += ch
    parts.append(cur)
    for p in parts:
        if p.strip():
            for q in expand(p):
                out.append(prefix + q)
    return out

edges = {f: set() for f in files}
use_re = re.compile(r'^\s*(?:pub(?:\([^)]*\))?\s+)?use\s+([^;]*);', re.S | re.M)
for f in files:
    text = open(os.path.join(root, f)).read()
    # drop test modules: `#[cfg(test)] mod tests { ... }` at the end of files
    cut = re.search(r'^#\[cfg\(test\)\]\s*\nmod \w+ \{', text, re.M)
    if cut and '--with-tests' not in sys.argv:
        text = text[:cut.start()]
    me = module_of(f)
    # comments (doc links among them) do not import
    code = re.sub(r'//[^\n]*', '', text)
    paths = []
    for m in use_re.finditer(code):
        paths += expand(m.group(1))
    # paths written in the code itself: `crate::arrow::ArrowShape`, `super::trig::AngleError`
    for m in re.finditer(r'(?<![\w:])((?:crate|super)(?:::(?:super|\w+))+)', code):
        paths.append(m.group(1).split('::'))
    for path in paths:
        if True:
            path = [s.split(' as ')[0].strip() for s in path]
            if not path: continue
            if path[0] == 'crate':
                mod = []; rest = path[1:]
            elif path[0] == 'super':
                mod = me[:-1] if not (f.endswith('mod.rs')) else me[:-1]
                # a file `a/b.rs` is module a::b; super = a. For mod.rs, me is already the dir.
                rest = path[1:]
                while rest and rest[0] == 'super':
                    mod = mod[:-1]; rest = rest[1:]
            else:
                continue
            target = file_of(mod)
            for s in rest:
                if s == 'self': break
                t = file_of(mod + [s])
                if t is None: break
                mod = mod + [s]; target = t
            if target and target != f:
                edges[f].add(target)

# Tarjan
index = {}; low = {}; stack = []; on = set(); sccs = []; n = [0]
sys.setrecursionlimit(10000)
def strong(v):
    index[v] = low[v] = n[0]; n[0] += 1; stack.append(v); on.add(v)
    for w in sorted(edges[v]):
        if w not in index:
            strong(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v: break
        if len(comp) > 1: sccs.append(sorted(comp))
for v in sorted(files):
    if v not in index: strong(v)

cycles = []
def simple_cycles(comp):
    comp = set(comp); order = sorted(comp)
    for i, s in enumerate(order):
        allowed = set(order[i:])
        path = [s]
        def dfs(v):
            for w in sorted(edges[v] & allowed):
                if w == s:
                    cycles.append(list(path))
                elif w not in path and len(cycles) < 200:
                    path.append(w); dfs(w); path.pop()
        dfs(s)
for c in sccs: simple_cycles(c)
print(f'{len(sccs)} circle groups, {len(cycles)} simple circles')
for c in sccs: print('  group:', ' '.join(c))
for c in cycles: print('  circle:', ' -> '.join(c + [c[0]]))
sys.exit(1 if sccs else 0)
