#!/usr/bin/env python3
"""The house rules of the production sources hold: no file longer than 700 lines, no function
longer than 80, no class or struct with more than 25 data members; the README, for a user
with five minutes, is at most 250 lines (the rest is in doc/); and a plate backend is small to
write: `PlateModel` declares at most 15 pure virtual functions and 22 virtual in all, and the
smallest backend, the tests' piston (tests/piston_plate.cc), which the contract suite runs, is
at most 80 lines.

The production sources are the .h and .cc files of src/ and of the plate backends, which the
command line gives, as the top-level CMakeLists.txt lists them (GRAINDAMP_BACKENDS):

    check_house.py SOURCE_DIR --backends fdtd fem modal

With --self-test it checks itself instead, on a small tree of its own: a long file, a long
function and a fat class found, a clean file left alone.

A file's length is its count of lines. A function's is the lines of its body, from the line
of its opening brace to that of its closing brace; a lambda, or a local class, inside it is a
part of it. A class's data members are the non-static ones declared directly in its body
(those of a nested class are the nested class's), each declarator one: `double a = 0, b;` is
two. The sources are read as clang-format writes them (.clang-format), by a brace scanner that
skips comments, string and character literals and preprocessor lines; namespaces, classes,
enums and braced initialisers are not functions. Exit status 1, with every breach, if any; the
largest files, functions and classes are printed either way.
"""

import argparse
import os
import re
import sys
import tempfile

MAX_FILE_LINES = 700
MAX_README_LINES = 250
MAX_PURE_VIRTUAL = 15
MAX_VIRTUAL = 22
MAX_SMALLEST_BACKEND_LINES = 80
MAX_FUNCTION_LINES = 80
MAX_DATA_MEMBERS = 25
SHOWN = 5


class ScanError(Exception):
    pass


def blank(text):
    """The text with comments, the insides of string and character literals and preprocessor
    lines turned into spaces, every newline kept, so that offsets and line numbers hold."""
    out = list(text)
    n = len(text)
    i = 0
    line_start = True  # only blanks since the last newline

    def wipe(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = text[i]
        if c == "\n":
            line_start = True
            i += 1
            continue
        if c in " \t\r\f\v":
            i += 1
            continue
        if line_start and c == "#":
            j = i
            while j < n and not (text[j] == "\n" and text[j - 1] != "\\"):
                # a comment in a directive may run past the end of its line
                if text.startswith("/*", j):
                    close = text.find("*/", j + 2)
                    j = n if close < 0 else close + 2
                    continue
                j += 1
            wipe(i, j)
            i = j
            continue
        line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            wipe(i, j)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise ScanError(f"line {text.count(chr(10), 0, i) + 1}: a comment never closed")
            wipe(i, j + 2)
            i = j + 2
        elif c == '"':
            raw = re.search(r'(?:\b(?:u8|u|U|L))?R$', text[max(0, i - 3):i])
            if raw and not re.match(r"\w", text[i - len(raw.group(0)) - 1:i - len(raw.group(0))]):
                match = re.match(r'"([^()\\\s]{0,16})\(', text[i:])
                if not match:
                    raise ScanError(f"line {text.count(chr(10), 0, i) + 1}: a raw string")
                close = text.find(")" + match.group(1) + '"', i)
                if close < 0:
                    raise ScanError(f"line {text.count(chr(10), 0, i) + 1}: a raw string "
                                    "never closed")
                end = close + len(match.group(1)) + 2
                wipe(i + 1, end - 1)
                i = end
            else:
                i = skip_quoted(text, i, '"', out)
        elif c == "'":
            # a digit separator (1'000) or a character literal
            k = i
            while k > 0 and (text[k - 1].isalnum() or text[k - 1] in "_'."):
                k -= 1
            if k < i and text[k].isdigit():
                i += 1
            else:
                i = skip_quoted(text, i, "'", out)
        else:
            i += 1
    return "".join(out)


def skip_quoted(text, i, quote, out):
    j = i + 1
    while j < len(text) and text[j] != quote:
        if text[j] == "\n":
            raise ScanError(f"line {text.count(chr(10), 0, i) + 1}: a literal never closed")
        j += 2 if text[j] == "\\" else 1
    if j >= len(text):
        raise ScanError(f"line {text.count(chr(10), 0, i) + 1}: a literal never closed")
    for k in range(i + 1, j):
        out[k] = " "
    return j + 1


def matching_braces(code):
    """For every { its }, of code already blanked."""
    match, stack = {}, []
    for i, c in enumerate(code):
        if c == "{":
            stack.append(i)
        elif c == "}":
            if not stack:
                raise ScanError(f"line {code.count(chr(10), 0, i) + 1}: a }} without its {{")
            match[stack.pop()] = i
    if stack:
        raise ScanError(f"line {code.count(chr(10), 0, stack[-1]) + 1}: a {{ never closed")
    return match


def collapse(text, opening, closing):
    """The text with the inside of every outermost pair opening ... closing removed."""
    out, depth = [], 0
    for c in text:
        if c == opening:
            if depth == 0:
                out.append(c)
            depth += 1
        elif c == closing and depth > 0:
            depth -= 1
            if depth == 0:
                out.append(c)
        elif depth == 0:
            out.append(c)
    return "".join(out)


OPERATOR = re.compile(r"\boperator\s*(\(\s*\)|\[\s*\]|->\*?|<=>|<<=|>>=|<<|>>|&&|\|\||\+\+|--"
                      r"|[-+*/%^&|~!=<>,]=?|new\s*\[\s*\]|delete\s*\[\s*\]|new\b|delete\b"
                      r"|\w[\w\s:<>*&]*?(?=\s*\())")
ACCESS = re.compile(r"^\s*(?:(?:public|private|protected)\s*:(?!:)\s*)+")
ATTRIBUTE = re.compile(r"\[\[.*?\]\]", re.S)


def outer(head):
    """A head (the text before a { or a ;) reduced to its shape: access labels, attributes and
    operator names gone, the insides of parentheses and braces removed, `->` a blank."""
    head = ACCESS.sub(" ", head)
    head = ATTRIBUTE.sub(" ", head)
    head = OPERATOR.sub(" operator@ ", head)
    head = collapse(collapse(head, "(", ")"), "{", "}")
    return head.replace("->", "  ").strip()


def without_template(shape):
    """The shape without a leading `template <...>`."""
    match = re.match(r"\s*template\s*<", shape)
    if not match:
        return shape
    depth, i = 1, match.end()
    while i < len(shape) and depth:
        depth += {"<": 1, ">": -1}.get(shape[i], 0)
        i += 1
    return without_template(shape[i:])


def top_level(shape, chars):
    """Offsets of chars in shape outside angle brackets (< > counted only before a top-level =)."""
    found, angle, assigned = [], 0, False
    for i, c in enumerate(shape):
        if c == "=" and angle == 0 and not assigned and not re.match(r"[=!<>]", shape[i - 1:i]) \
                and shape[i + 1:i + 2] != "=":
            assigned = True
        if not assigned and c == "<":
            angle += 1
        elif not assigned and c == ">" and angle:
            angle -= 1
        elif c in chars and angle == 0:
            found.append(i)
        if c == "," and angle == 0:
            assigned = False
    return found


def assignment(shape):
    for i in top_level(shape, "="):
        if shape[i - 1:i] not in ("=", "!", "<", ">") and shape[i + 1:i + 2] != "=":
            return i
    return -1


CLASS_HEAD = re.compile(r"^(?:typedef\s+)?(class|struct|union)\b\s*(?:alignas\(\)\s*)?"
                        r"((?:::)?\w+(?:::\w+)*(?:<.*>)?)?\s*(?:final\b\s*)?(?::(?!:).*)?$", re.S)
ENUM_HEAD = re.compile(r"^(?:typedef\s+)?enum\b(?:\s+(?:class|struct)\b)?\s*(\w+)?\s*"
                       r"(?::(?!:).*)?$", re.S)
# a namespace, or a linkage block (extern "C", its string blanked)
NAMESPACE_HEAD = re.compile(r"^(?:inline\s+)?namespace\b|^extern\s*\"\s*\"$")


def classify(head):
    """What a { at declaration scope opens, from the text before it: ('namespace',), ('class',
    name), ('enum',), ('function',) or ('init',) (a braced initialiser, a member's among them)."""
    if head.count("(") > head.count(")") or head.count("[") > head.count("]"):
        return ("init",)  # a braced initialiser in parentheses: `f(x, {1, 2})`, `= {}`
    shape = outer(head)
    if NAMESPACE_HEAD.match(shape):
        return ("namespace",)
    shape = without_template(shape).strip()
    equal = assignment(shape)
    if equal >= 0:
        # a lambda given a name at namespace or class scope is a function; other initialisers not
        after = shape[equal + 1:].strip()
        lambda_ = re.match(r"\[.*\]\s*(\(\))?[\w\s:<>,*&]*$", after, re.S)
        return ("function",) if lambda_ else ("init",)
    match = CLASS_HEAD.match(shape)
    if match:
        return ("class", match.group(2) or "(anonymous)")
    if ENUM_HEAD.match(shape):
        return ("enum",)
    parens = top_level(shape, "(")
    if not parens:
        return ("init",)  # `Type name{...}` or `Type name[]{...}`
    # a constructor's initialiser list: a brace after a member's name is its initialiser, the
    # one after the last initialiser the body
    colon = re.search(r"(?<!:):(?!:)", shape[parens[0]:])
    if colon:
        last = re.split(r"[,:](?!:)", shape[parens[0] + colon.end():])[-1].strip()
        last = re.sub(r"\.\.\.$", "", last).strip()
        if last and (last[-1].isalnum() or last[-1] in "_>"):
            return ("init",)
    return ("function",)


def blanked(pattern, text):
    """The text with pattern's matches turned into as many blanks."""
    return pattern.sub(lambda match: " " * len(match.group(0)), text)


def function_name(head):
    """The name of the function a head declares, and its offset in the head."""
    shape = blanked(ATTRIBUTE, blanked(ACCESS, head))
    plain = blanked(OPERATOR, shape).replace("->", "  ")  # for the depth in angle brackets
    for match in re.finditer(r"((?:~?\w+\s*(?:<[^(){};]*>)?\s*::\s*)*(?:operator\s*\(\s*\)|"
                             r"operator\s*[^\s(]+|~?\w+))\s*\(", shape):
        before = plain[:match.start(1)]
        if match.group(1) not in ("decltype", "alignas", "noexcept", "__attribute__") and \
                before.count("<") == before.count(">"):
            return re.sub(r"\s+", "", match.group(1)), match.start(1)
    lam = re.search(r"(\w+)\s*=\s*\[", shape)
    if lam:
        return lam.group(1), lam.start(1)
    return "(unnamed)", len(shape) - len(shape.lstrip())


def declarators(statement):
    """The data members a statement at class scope declares (0 for a function, a type, a
    static, a using, a friend ...), each declarator one."""
    shape = outer(statement)
    if not shape or re.match(r"(template|using|typedef|friend|static_assert|namespace)\b", shape):
        return 0
    if re.search(r"\bstatic\b", shape) or re.match(r"enum\b", shape):
        return 0
    if re.match(r"(class|struct|union)\s+[\w:]+\s*$", shape):
        return 0  # a declaration of a nested class
    equal = assignment(shape)
    before = shape if equal < 0 else shape[:equal]
    parens = top_level(before, "(")
    if parens:
        # a pointer or reference to a function (or array) is data: `void (*call)(int);`
        pointer = re.match(r"[^(=]*\(\s*[*&]", ATTRIBUTE.sub(" ", statement))
        if not pointer or "operator@" in shape:
            return 0
    return len(top_level(shape, ",")) + 1


class Scan:
    """The functions and classes of one file: (name, line, lines of body) and (name, line,
    data members)."""

    def __init__(self, text):
        self.code = blank(text)
        self.match = matching_braces(self.code)
        self.functions, self.classes = [], []
        self.declaration_scope(0, len(self.code), None, False)

    def line(self, offset):
        return self.code.count("\n", 0, offset) + 1

    def declaration_scope(self, start, end, members, in_function):
        """Namespace, file or class scope: members counts a class's data members, in_function
        says the scope is a local class's, whose member functions are its function's."""
        code, i, head_start, type_body = self.code, start, start, None
        while i < end:
            c = code[i]
            if c == ";":
                if members is not None:
                    if type_body is not None:
                        # `struct { ... } a, b;`: the declarators after the nested type's body
                        tail = code[type_body:i]
                        head = ACCESS.sub(" ", code[head_start:i])
                        if tail.strip() and not re.match(r"\s*(typedef|static)\b", head):
                            members[0] += declarators("T " + tail)
                    else:
                        members[0] += declarators(code[head_start:i])
                head_start, type_body = i + 1, None
            elif c == "{":
                close = self.match[i]
                kind = ("init",) if type_body is not None else classify(code[head_start:i])
                if kind[0] == "namespace":
                    self.declaration_scope(i + 1, close, None, in_function)
                    head_start = close + 1
                elif kind[0] == "class":
                    self.a_class(kind[1], head_start, i, close, in_function)
                    type_body = close + 1
                elif kind[0] == "enum":
                    type_body = close + 1
                elif kind[0] == "function":
                    if not in_function:
                        name, at = function_name(code[head_start:i])
                        self.functions.append((name, self.line(head_start + at),
                                               self.line(close) - self.line(i) + 1))
                    self.function_body(i + 1, close)
                    equal = assignment(outer(code[head_start:i]))
                    if equal >= 0:  # a lambda's body: the declaration runs on to its ;
                        i = close + 1
                        continue
                    head_start = close + 1
                i = close  # an initialiser stays a part of its head
            i += 1

    def a_class(self, name, head_start, opening, close, in_function):
        members = [0]
        self.declaration_scope(opening + 1, close, members, in_function)
        head = self.code[head_start:opening]
        keyword = re.search(r"\b(class|struct|union)\s+(alignas\s*\([^)]*\)\s*)?" +
                            re.escape(name) + r"\b", head)
        start = head_start + (keyword.start() if keyword else len(head) - len(head.lstrip()))
        self.classes.append((name, self.line(start), members[0]))

    def function_body(self, start, end):
        """Only local classes matter inside a function: their data members."""
        code, i, head_start = self.code, start, start
        while i < end:
            c = code[i]
            if c in ";}":
                head_start = i + 1
            elif c == "{":
                close = self.match[i]
                head = code[head_start:i]
                shape = without_template(outer(head)).strip()
                match = CLASS_HEAD.match(shape)
                if match and re.match(r"\s*(?:template\b.*?)?(class|struct|union)\b", head, re.S):
                    self.a_class(match.group(2) or "(anonymous)", head_start, i, close, True)
                    i = close
                head_start = i + 1
            i += 1


def production_files(source_dir, backends):
    for top in ["src"] + backends:
        for folder, subfolders, files in os.walk(os.path.join(source_dir, top)):
            subfolders.sort()
            for name in sorted(files):
                if name.endswith((".h", ".cc")):
                    path = os.path.relpath(os.path.join(folder, name), source_dir)
                    yield path.replace(os.sep, "/")


def check(source_dir, backends, limits=(MAX_FILE_LINES, MAX_FUNCTION_LINES, MAX_DATA_MEMBERS)):
    """The breaches, and the figures: (lines, path), (lines, where, name), (members, where,
    name)."""
    max_file, max_function, max_members = limits
    breaches, files, functions, classes = [], [], [], []
    for path in production_files(source_dir, backends):
        with open(os.path.join(source_dir, path), encoding="utf-8") as f:
            text = f.read()
        lines = len(text.splitlines())
        files.append((lines, path))
        if lines > max_file:
            breaches.append(f"{path}:1: file of {lines} lines (limit {max_file})")
        try:
            scan = Scan(text)
        except ScanError as e:
            breaches.append(f"{path}: could not be scanned: {e}")
            continue
        for name, line, length in scan.functions:
            functions.append((length, f"{path}:{line}", name))
            if length > max_function:
                breaches.append(f"{path}:{line}: function {name} of {length} lines "
                                f"(limit {max_function})")
        for name, line, members in scan.classes:
            classes.append((members, f"{path}:{line}", name))
            if members > max_members:
                breaches.append(f"{path}:{line}: class {name} with {members} data members "
                                f"(limit {max_members})")
    return breaches, files, functions, classes


def largest(rows):
    return sorted(rows, key=lambda row: (-row[0],) + row[1:])[:SHOWN]


def self_test():
    """The check on a tree whose breaches are known."""
    long_body = "".join(f"      total += {k};\n" for k in range(80))
    members = "".join(f"    double m{k} = 0, n{k};\n" for k in range(13))
    files = {
        # 701 lines of declarations, nothing else wrong
        "src/base/long_file.h": "#pragma once\n" + "".join(f"int v{k};\n" for k in range(700)),
        # a function whose body is 82 lines, a lambda in it, braces in a string and a comment
        "fdtd/long_function.cc":
            "namespace graindamp\n{\n  int\n  long_one(int total)\n  {\n"
            "    auto f = [&](int k) {\n      return k + total; // }\n    };\n"
            + long_body + '    const char *s = "}}";\n  }\n} // namespace graindamp\n',
        # 26 data members, beside statics, functions and a nested struct's
        "src/dem/fat_class.h":
            "#pragma once\nnamespace graindamp\n{\n  struct Fat\n  {\n"
            "    static constexpr int ignored = 3;\n    struct Nested\n    {\n"
            "      double a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p, q, r, s, t, u, v;\n"
            "    };\n    double\n    sum() const\n    {\n      return m0 + n0;\n    }\n"
            + members + "  };\n} // namespace graindamp\n",
        # within every limit: an 80-line function, 25 data members, and what the scanner must
        # not take for braces, functions or members
        "modal/clean.cc":
            "#define BLOCK(x) \\\n  {                \\\n    x;             \\\n\n"
            "namespace graindamp\n{\n  class Clean\n  {\n  public:\n    Clean(int a)\n"
            "      : x{a}\n      , y(a)\n    {}\n"
            "    void\n    take(int a, const std::vector<int> &v = {});\n"
            "    Clean &\n    operator=(const Clean &) = default;\n\n  private:\n"
            + "".join(f"    std::map<int, double> w{k};\n" for k in range(20))
            + "    int x, y;\n    std::function<void(int)> call;\n"
            "    void (*hook)(int) = nullptr;\n    static int shared;\n    double d{1'000};\n"
            "  };\n\n"
            "  int\n  fine(int total)\n  {\n"
            "    const char *r = R\"x({{)x\";\n    char        c = '{';\n"
            + "".join(long_body.splitlines(True)[:76]) + "  }\n} // namespace graindamp\n",
    }
    with tempfile.TemporaryDirectory() as tree:
        for path, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(tree, path)), exist_ok=True)
            with open(os.path.join(tree, path), "w") as f:
                f.write(text)
        breaches, _, functions, classes = check(tree, ["fdtd", "modal"])
    found = sorted(line.split(":")[0] for line in breaches)
    expected = ["fdtd/long_function.cc", "src/base/long_file.h", "src/dem/fat_class.h"]
    figures = sorted(row[0] for row in functions) + sorted(row[0] for row in classes)
    expected_figures = [1, 3, 80, 86] + [22, 25, 26]
    print(f"check_house --self-test: found {found}, expected {expected}; function lengths and "
          f"members {figures}, expected {expected_figures}")
    for line in breaches:
        print("  " + line)
    return 0 if found == expected and figures == expected_figures else 1


def plate_interface_breaches(source_dir):
    """PlateModel's virtual functions (the destructor counted) and the piston's length."""
    with open(os.path.join(source_dir, "src/plate/plate_model.h")) as header:
        text = header.read()
    body = text[text.index("class PlateModel"):]
    body = body[:body.index("\n  };")]
    virtual = len(re.findall(r"\bvirtual\b", body))
    pure = len(re.findall(r"\)\s*(const\s*)?=\s*0\s*;", body))
    with open(os.path.join(source_dir, "tests/piston_plate.cc")) as piston:
        piston_lines = sum(1 for _ in piston)
    print(f"check_house: PlateModel {pure} pure virtual functions, {virtual} virtual in all; "
          f"tests/piston_plate.cc {piston_lines} lines")
    breaches = []
    if pure > MAX_PURE_VIRTUAL or virtual > MAX_VIRTUAL:
        breaches.append(f"src/plate/plate_model.h:1: PlateModel has {pure} pure virtual "
                        f"functions and {virtual} virtual (limits {MAX_PURE_VIRTUAL} and "
                        f"{MAX_VIRTUAL}: a backend implements physics, not hooks)")
    if piston_lines > MAX_SMALLEST_BACKEND_LINES:
        breaches.append(f"tests/piston_plate.cc:1: {piston_lines} lines (limit "
                        f"{MAX_SMALLEST_BACKEND_LINES}: the smallest backend shows what a "
                        "backend must write)")
    return breaches


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source_dir")
    parser.add_argument("--backends", nargs="+", required=True)
    options = parser.parse_args()
    breaches, files, functions, classes = check(options.source_dir, options.backends)
    with open(os.path.join(options.source_dir, "README.md")) as readme:
        readme_lines = sum(1 for _ in readme)
    if readme_lines > MAX_README_LINES:
        breaches.append(f"README.md:1: {readme_lines} lines (limit {MAX_README_LINES}: the user "
                        "guide, theory and validation belong in doc/)")
    print(f"check_house: README.md {readme_lines} lines")
    breaches += plate_interface_breaches(options.source_dir)
    print("check_house: the largest files: " +
          ", ".join(f"{path} {lines}" for lines, path in largest(files)))
    print("check_house: the longest functions: " +
          ", ".join(f"{name} ({where}) {lines}" for lines, where, name in largest(functions)))
    print("check_house: the classes with most data members: " +
          ", ".join(f"{name} ({where}) {n}" for n, where, name in largest(classes)))
    for line in breaches:
        print(line)
    print(f"check_house: {len(breaches)} breaches of the house rules (files at most "
          f"{MAX_FILE_LINES} lines, functions at most {MAX_FUNCTION_LINES}, classes at most "
          f"{MAX_DATA_MEMBERS} data members; {len(files)} files of src, "
          f"{', '.join(options.backends)})")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
