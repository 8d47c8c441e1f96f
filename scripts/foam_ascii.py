"""Read ascii OpenFOAM fields with the standard library alone, for the scripts that compare wap
with the OpenFOAM reference (compare_nose_flow.py) or write its start (openfoam_vortex_start.py).

A field file holds `internalField nonuniform List<T> N ( ... )`, then one entry per boundary
patch, each a `value nonuniform List<T> M ( ... )` or a uniform value. Scalars come back as a
list of floats, vectors as a list of tuples of floats. Binary files and missing lists raise
FoamFormatError, whose message names the file and what to do.

The mesh's bare lists (`constant/polyMesh/owner`: `N ( ... )` after the header, no `List<T>`)
and its patches' face ranges (`constant/polyMesh/boundary`) are read here too, so that no
script parses OpenFOAM's formats on its own.
"""
import itertools
import re

LIST = re.compile(r'List<\w+>\s*(\d+)\s*\(')
VECTOR = re.compile(r'\(([^()]*)\)')
INTERNAL = re.compile(r'^(internalField|value)\s', re.M)
BARE_LIST = re.compile(r'^(\d+)\s*\(', re.M)  # a labelList's size, then its opening bracket


class FoamFormatError(ValueError):
    pass


def read_text(path, hint=''):
    """The file's text; a binary file or an unreadable one raises FoamFormatError."""
    try:
        with open(path) as f:
            return f.read()
    except UnicodeDecodeError:
        raise FoamFormatError(f'{path}: not ascii (set writeFormat ascii in system/controlDict '
                              f'or run foamFormatConvert){hint}') from None
    except OSError as e:
        raise FoamFormatError(f'{path}: {e.strerror}{hint}') from None


def read_list(text, start=0, where='field'):
    """The first nonuniform List at or after `start` in `text`."""
    m = LIST.search(text, start)
    if not m:
        raise FoamFormatError(f'{where}: no nonuniform list')
    n = int(m.group(1))
    body = text[m.end():]
    if body.lstrip().startswith('('):
        items = [tuple(float(v) for v in g.group(1).split())
                 for g in itertools.islice(VECTOR.finditer(body), n)]
    else:
        items = [float(v) for v in body.split(None, n)[:n]]
    if len(items) != n:
        raise FoamFormatError(f'{where}: {len(items)} entries where the header says {n}')
    return items


def internal_field(path, hint=''):
    """The internalField's values (the first `value` list of a boundary-only file)."""
    text = read_text(path, hint)
    m = INTERNAL.search(text)
    if not m:
        raise FoamFormatError(f'{path}: no internalField{hint}')
    return read_list(text, m.start(), path)


def write_internal_vectors(path, pattern, vectors, refusal):
    """Replace the internalField that PATTERN (a compiled regex) matches in the file at PATH by
    `nonuniform List<vector>` of VECTORS ((x, y) pairs; z = 0), keeping the rest of the file.
    FoamFormatError naming the file and REFUSAL when it cannot be read or PATTERN is not found."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise FoamFormatError(f'{path}: {e.strerror}') from None
    if not pattern.search(text):
        raise FoamFormatError(f'{path}: {refusal}')
    body = '\n'.join('(%.12g %.12g 0)' % (u, v) for u, v in vectors)
    field = f'internalField   nonuniform List<vector>\n{len(vectors)}\n(\n{body}\n)\n;'
    with open(path, 'w') as f:
        f.write(pattern.sub(lambda _: field, text, count=1))


def patch_field(path, patch):
    """The values of boundary patch `patch`."""
    text = read_text(path)
    k = text.find('\n    ' + patch + '\n')
    if k < 0:
        raise FoamFormatError(f'{path}: no patch {patch}')
    return read_list(text, k, f'{path}, patch {patch}')


def label_list(path):
    """The labels of a bare labelList file, such as constant/polyMesh/owner."""
    text = read_text(path)
    header = text.find('FoamFile')
    start = text.find('}', header) + 1 if header >= 0 else 0
    m = BARE_LIST.search(text, start)
    if not m:
        raise FoamFormatError(f'{path}: no list (expected a size, then "(")')
    n = int(m.group(1))
    items = text[m.end():].split(None, n)[:n]
    try:
        labels = [int(v) for v in items]
    except ValueError:
        raise FoamFormatError(f'{path}: a label is not an integer') from None
    if len(labels) != n:
        raise FoamFormatError(f'{path}: {len(labels)} labels where the header says {n}')
    return labels


def patch_faces(path, patch):
    """(startFace, nFaces) of boundary patch `patch` in constant/polyMesh/boundary."""
    text = read_text(path)
    m = re.search(r'^\s*' + re.escape(patch) + r'\s*\{([^}]*)\}', text, re.M)
    if not m:
        raise FoamFormatError(f'{path}: no patch {patch}')
    entry = {}
    for key in ('startFace', 'nFaces'):
        k = re.search(key + r'\s+(\d+)\s*;', m.group(1))
        if not k:
            raise FoamFormatError(f'{path}, patch {patch}: no {key}')
        entry[key] = int(k.group(1))
    return entry['startFace'], entry['nFaces']
