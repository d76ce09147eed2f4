#!/usr/bin/env python3
"""Function lengths of C++ sources, by brace matching (issue 25: functions a reader can hold).

Usage: function_lengths.py [--max N] [--top K] [--allow NAME]... DIR_OR_FILE...
Prints every function (free, member, or an inline body in a header) longer than --max lines (150)
as `path:line: name: N lines`, longest first, and exits 1 when there is any not named by an
--allow (a function being split elsewhere, listed with its reason where the check is registered);
--top K lists the K longest whatever their length (exit status unchanged). A function's length runs from the line of
its name to the line of its closing brace, comments and blank lines included: what a reader has
to hold. Lambdas and local classes count toward the function that contains them.

How it works (no compiler front end): comments, string and character literals (raw strings
included) and preprocessor lines are blanked, then the braces are matched. A `{` at namespace or
class scope opens a function body when the text before it, back to the previous `;`, `{` or `}`,
holds a parameter list `( ... )` and no `=` outside parentheses (a constructor's member
initialisers `a_{x}` are recognised as such); `namespace`, `class`, `struct`, `union`, `enum`
bodies are scopes, anything else (aggregate initialisers) is data.
"""
import os
import re
import sys

EXTENSIONS = ('.cpp', '.cc', '.cxx', '.h', '.hpp')
NOT_A_NAME = {'noexcept', 'decltype', 'alignas', 'throw', 'requires', '__attribute__',
              'sizeof', 'alignof', 'static_assert'}
TOKEN = re.compile(r'[A-Za-z_]\w*|\d[\w.\']*|::|->|[=!<>+\-*/%&|^]=|\S')


def blank(text):
    """Replaces comments, literals and preprocessor lines with spaces, keeping every newline."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if c == '\n':
            out.append(c)
            i += 1
            line_start = True
            continue
        if line_start and c in ' \t':
            out.append(c)
            i += 1
            continue
        if line_start and c == '#':  # preprocessor line, with backslash continuations
            while i < n and text[i] != '\n':
                if text[i] == '\\' and i + 1 < n and text[i + 1] == '\n':
                    out.append(' \n')
                    i += 2
                    continue
                out.append(' ')
                i += 1
            continue
        line_start = False
        if text.startswith('//', i):
            while i < n and text[i] != '\n':
                out.append(' ')
                i += 1
            continue
        if text.startswith('/*', i):
            end = text.find('*/', i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:end]))
            i = end
            continue
        m = re.match(r'(?:u8|u|U|L)?R"([^()\\\s]{0,16})\(', text[i:i + 40])
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == '_')):
            end = text.find(')' + m.group(1) + '"', i + m.end())
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:end]))
            i = end
            continue
        if c == '"' or (c == "'" and not is_digit_separator(text, i)):
            j = i + 1
            while j < n and text[j] != c and text[j] != '\n':
                j += 2 if text[j] == '\\' else 1
            j = min(j + 1, n)
            out.append(' ' * (j - i))
            i = j
            continue
        out.append(c)
        i += 1
    return ''.join(out)


def is_digit_separator(text, i):
    """A quote inside a number (1'000) rather than the start of a character literal."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] == '_'):
        j -= 1
    word = text[j:i]
    return bool(word) and word[0].isdigit()


def tokens(clean):
    line = 1
    pos = 0
    for m in TOKEN.finditer(clean):
        line += clean.count('\n', pos, m.start())
        pos = m.start()
        yield m.group(0), line


def depth0(head):
    """The tokens of head at parenthesis depth 0, with their indices."""
    depth = 0
    for k, (tok, _) in enumerate(head):
        if tok in '([':
            depth += 1
        elif tok in ')]':
            depth -= 1
        elif depth == 0:
            yield k, tok


def function_name(head):
    """(name, line) of the function whose body follows head, or None when the brace is not one."""
    words = [t for t, _ in head]
    if 'namespace' in words or words == ['extern']:
        return None
    if '(' not in words:
        return None  # class / struct / enum bodies, aggregate data
    top = list(depth0(head))
    if any(tok == '=' and (k == 0 or words[k - 1] != 'operator') for k, tok in top):
        return None  # `x = { ... }` or a lambda at namespace scope: data
    if any(tok in ('class', 'struct', 'union', 'enum') for _, tok in top) and \
            words.index('(') > min(k for k, t in top if t in ('class', 'struct', 'union', 'enum')) \
            and 'template' not in words:
        return None
    # A constructor's member initialisers `f(...) : a_(x), b_{y}` are not its name.
    end = next((k for k, tok in top if tok == ':' and k > 0 and words[k - 1] == ')'), len(words))
    best = None
    depth = 0
    for k, tok in enumerate(words[:end]):
        if tok == '(':
            if depth == 0 and k > 0:
                prev = words[k - 1]
                if prev in (')', ']') and k >= 3 and words[k - 3] == 'operator':
                    best = ('operator' + words[k - 2] + prev, head[k - 3][1])
                elif prev == '>':  # an explicit specialisation f<T>(...)
                    j, angle = k - 1, 0
                    while j > 0 and (angle or words[j] == '>'):
                        angle += {'>': 1, '<': -1}.get(words[j], 0)
                        j -= 1
                        if angle == 0:
                            break
                    if re.match(r'[A-Za-z_~]', words[j]):
                        best = (words[j] + '<>', head[j][1])
                elif re.match(r'[A-Za-z_~]', prev) and prev not in NOT_A_NAME:
                    name = prev
                    j = k - 1
                    while j >= 2 and words[j - 1] == '::':
                        name = words[j - 2] + '::' + name
                        j -= 2
                    best = (name, head[k - 1][1])
                elif k >= 2 and words[k - 2] == 'operator':
                    best = ('operator' + prev, head[k - 2][1])
            depth += 1
        elif tok == ')':
            depth -= 1
    return best


def in_member_initialisers(head):
    """True when head is `f(...) : a_(x), b_` so that the coming `{` initialises b_."""
    words = [t for t, _ in head]
    top = list(depth0(head))
    after_params = False
    for k, tok in top:
        if tok == ':' and k > 0 and words[k - 1] == ')':
            after_params = True
    if not after_params or not words:
        return False
    return bool(re.match(r'[A-Za-z_]', words[-1])) or words[-1] == '>'


def functions(path):
    with open(path, encoding='utf-8', errors='replace') as f:
        clean = blank(f.read())
    found = []
    stack = []  # entries: [kind, name, line]; kinds: scope, func, block, init
    head = []
    for tok, line in tokens(clean):
        inside = any(e[0] == 'func' for e in stack) or (stack and stack[-1][0] == 'block')
        if tok == '{':
            if inside:
                stack.append(['block', None, line])
            elif in_member_initialisers(head):
                stack.append(['init', None, line])
            else:
                named = function_name(head)
                if named:
                    stack.append(['func', named[0], named[1]])
                else:
                    stack.append(['scope' if '(' not in [t for t, _ in head] else 'block',
                                  None, line])
                head = []
            continue
        if tok == '}':
            if not stack:
                continue
            kind, name, start = stack.pop()
            if kind == 'func':
                found.append((line - start + 1, start, name))
            if kind == 'init':
                head.append(('}', line))
            elif not inside or kind == 'func':
                head = []
            continue
        if inside:
            continue
        if tok == ';':
            head = []
        elif tok == ':' and len(head) == 1 and head[0][0] in ('public', 'private', 'protected'):
            head = []
        else:
            head.append((tok, line))
    return found


def sources(args):
    for a in args:
        if os.path.isfile(a):
            yield a
            continue
        for root, dirs, files in os.walk(a):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(EXTENSIONS):
                    yield os.path.join(root, name)


def main(argv):
    limit, top, paths, allowed = 150, 0, [], set()
    it = iter(argv)
    for a in it:
        if a == '--max':
            limit = int(next(it))
        elif a == '--top':
            top = int(next(it))
        elif a == '--allow':
            allowed.add(next(it))
        else:
            paths.append(a)
    if not paths:
        print(__doc__.split('\n\n')[1], file=sys.stderr)
        return 2
    rows = []
    for path in sources(paths):
        rows += [(n, path, line, name) for n, line, name in functions(path)]
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    over = [r for r in rows if r[0] > limit and r[3] not in allowed]
    for n, path, line, name in (rows[:top] if top else over):
        print(f'{path}:{line}: {name}: {n} lines')
    if over:
        print(f'{len(over)} function(s) over {limit} lines: split them into named steps', file=sys.stderr)
    return 1 if over else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
