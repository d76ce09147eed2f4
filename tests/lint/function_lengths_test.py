#!/usr/bin/env python3
"""Self-test of function_lengths.py on generated sources: the lengths it reports for free
functions, members, constructors with brace initialisers and inline bodies, with braces hidden in
comments, strings and raw strings, and its exit status at the bar."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import function_lengths as fl  # noqa: E402


def body(n):
    """n lines: a signature line, n - 2 statements, the closing brace."""
    return ['  int x = 0;'] * (n - 2)


def main():
    lines = ['#include <string>', '#define OPEN {', 'namespace a {', 'namespace {', '']
    lines += ['int longOne(int v) {'] + body(151) + ['}', '']
    lines += ['int atTheBar(int v)', '{'] + body(149) + ['}', '']
    lines += ['struct S {', '  int m_{1};', '  S(int a) : m_{a}, n_(a) {'] + body(5) + ['  }',
              '  int inl() const { return 1; }', '  int n_;', '};', '']
    lines += ['void tricky() {', '  const char* s = "{{{";  // }}}', '  const char* r = R"x({)x";',
              '  char c = \'{\';', '  int big = 1\'000;', '  /* { */', '  auto f = [](int q) {', '    return q;',
              '  };', '}', '']
    lines += ['}  // namespace', '}  // namespace a', '']
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, 'sample.cpp')
        with open(path, 'w') as f:
            f.write('\n'.join(lines))
        found = {name: n for n, _, name in fl.functions(path)}
        expect = {'longOne': 151, 'atTheBar': 150, 'S': 5, 'inl': 1, 'tricky': 10}
        if found != expect:
            print(f'lengths {found}, expected {expect}')
            return 1
        script = os.path.join(HERE, 'function_lengths.py')
        over = subprocess.run([sys.executable, script, d], capture_output=True, text=True)
        allowed = subprocess.run([sys.executable, script, '--allow', 'longOne', d], capture_output=True, text=True)
        if over.returncode != 1 or 'longOne: 151 lines' not in over.stdout or 'atTheBar' in over.stdout:
            print('not flagged at 151 lines:', over.returncode, over.stdout, over.stderr)
            return 1
        if allowed.returncode != 0:
            print('--allow ignored:', allowed.stdout)
            return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
