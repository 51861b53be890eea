"""OpenFOAM dictionaries from Python: `write` formats a FoamFile from a structure (Dict of entries,
List, tuples, numbers, words), `write_label_list` a labelList (decomposePar's manual cell
decomposition), and `set_entry` changes one entry of an existing dictionary file in
place, keeping everything else (comments included), found by its path of keywords
("PIMPLE/momentumPredictor"), and refuses unless exactly one entry matches.
"""
import re

BANNER = """/*--------------------------------*- C++ -*----------------------------------*\\
  lecosim: %s. Written by cases/wachem2001/run (bedcase/%s).
\\*---------------------------------------------------------------------------*/
"""
RULE = "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"


class FoamDictError(Exception):
    pass


class Dict:
    """A dictionary: items are (keyword, value) or (keyword, value, comment), or a Comment."""

    def __init__(self, *items):
        self.items = list(items)


class List:
    """A parenthesised list written one element per line (blockMeshDict's vertices, blocks, ...)."""

    def __init__(self, *elements):
        self.elements = list(elements)


class Comment:
    def __init__(self, text):
        self.text = text


class Raw:
    """Text written as it is (e.g. 'hex (0 1 2 3 4 5 6 7) (9 50 1) simpleGrading (1 1 1)')."""

    def __init__(self, text):
        self.text = text


def number(x):
    """A number as OpenFOAM reads it back exactly (repr of a float round-trips)."""
    if isinstance(x, bool):
        raise FoamDictError("a bool is not an OpenFOAM value: write 'on' or 'off'")
    if isinstance(x, int):
        return str(x)
    x = float(x)
    return str(int(x)) if x.is_integer() and abs(x) < 1e15 else repr(x)


def inline(v):
    if isinstance(v, Raw):
        return v.text
    if isinstance(v, (int, float)):
        return number(v)
    if isinstance(v, str):
        return v
    if isinstance(v, tuple):
        return "(" + " ".join(inline(e) for e in v) + ")"
    raise FoamDictError("cannot write %r inline" % (v,))


def _short(d):
    """Whether a sub-dictionary fits on one line: a few plain entries, no comments, no blocks."""
    plain = all(not isinstance(i, Comment) and len(i) == 2 and not isinstance(i[1], (Dict, List)) for i in d.items)
    return plain and len(d.items) <= 3 and sum(len(i[0]) + len(inline(i[1])) + 3 for i in d.items) < 60


def _lines(d, indent):
    pad = " " * indent
    out = []
    width = max([len(i[0]) for i in d.items if not isinstance(i, Comment)] + [0])
    for item in d.items:
        if isinstance(item, Comment):
            out += [pad + "// " + line for line in item.text.split("\n")]
            continue
        key, value = item[0], item[1]
        comment = ("  // " + item[2]) if len(item) > 2 and item[2] else ""
        if isinstance(value, Dict) and _short(value):
            out.append("%s%-*s { %s }%s" % (pad, width, key, " ".join("%s %s;" % (i[0], inline(i[1])) for i in value.items),
                                            comment))
        elif isinstance(value, Dict):
            if comment:
                out.append(pad + comment.strip())
            out += [pad + key, pad + "{"] + _lines(value, indent + 4) + [pad + "}"]
        elif isinstance(value, List):
            if comment:
                out.append(pad + comment.strip())
            out += [pad + key, pad + "("]
            for e in value.elements:
                if isinstance(e, Dict):   # named blocks in a list: patch { ... } of blockMeshDict's boundary
                    out += _lines(e, indent + 4)
                else:
                    out.append(pad + "    " + inline(e))
            out += [pad + ");"]
        else:
            out.append("%s%-*s %s;%s" % (pad, width, key, inline(value), comment))
    return out


def write(path, cls, obj, content, what, writer, location=None):
    """Writes the FoamFile `obj` of class `cls` with the entries of the Dict `content`."""
    header = Dict(("version", "2.0"), ("format", "ascii"), ("class", cls), ("object", obj))
    if location:
        header.items.insert(3, ("location", '"%s"' % location))
    text = (BANNER % (what, writer) + "FoamFile\n{\n" + "\n".join(_lines(header, 4)) + "\n}\n" + RULE + "\n"
            + "\n".join(_lines(content, 0)) + "\n")
    with open(path, "w") as f:
        f.write(text)


_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:[^"\\]|\\.)*"|[{};]|[^\s{};"/]+|/', re.S)


def _entries(text, keys):
    """[(start, end)] of the values of every entry at the keyword path `keys` in `text`."""
    stack, pending, found = [], [], []   # pending: the tokens of the current entry (token, start, end)
    for m in _TOKEN.finditer(text):
        tok = m.group(0)
        if tok.startswith("//") or tok.startswith("/*"):
            continue
        if tok == "{":
            stack.append(pending[0][0] if pending else "")
            pending = []
        elif tok == "}":
            if stack:
                stack.pop()
            pending = []
        elif tok == ";":
            if len(pending) > 1 and stack == keys[:-1] and pending[0][0] == keys[-1]:
                found.append((pending[1][1], pending[-1][2]))
            pending = []
        else:
            pending.append((tok, m.start(), m.end()))
    return found


def set_entry(path, keypath, value):
    """Sets `keypath` ("solvers/p/solver") of the dictionary file at path to `value` (text),
    keeping the rest of the file as it is. FoamDictError unless exactly one entry matches."""
    with open(path) as f:
        text = f.read()
    matches = _entries(text, keypath.split("/"))
    if len(matches) != 1:
        raise FoamDictError("%s: %d entries '%s' (need exactly one to set it to %s)" % (path, len(matches), keypath, value))
    start, end = matches[0]
    with open(path, "w") as f:
        f.write(text[:start] + value + text[end:])


def get_entry(path, keypath):
    """The text of the value of `keypath` in the dictionary file at path, or None if absent."""
    with open(path) as f:
        text = f.read()
    matches = _entries(text, keypath.split("/"))
    return text[matches[0][0]:matches[0][1]] if matches else None


def write_label_list(path, obj, labels, what, writer):
    """Writes the FoamFile `obj` of class labelList: the count, then one label a line in parentheses
    (decomposePar's manual cell decomposition, constant/<dataFile>)."""
    header = Dict(("version", "2.0"), ("format", "ascii"), ("class", "labelList"), ("object", obj))
    text = (BANNER % (what, writer) + "FoamFile\n{\n" + "\n".join(_lines(header, 4)) + "\n}\n" + RULE + "\n"
            + "%d\n(\n%s\n)\n" % (len(labels), "\n".join(str(int(v)) for v in labels)))
    with open(path, "w") as f:
        f.write(text)
