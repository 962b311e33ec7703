#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""float_splits.py PDF... -- the page breaks where a float stands between the
two halves of a sentence (issue 30.7), a heuristic on `pdftotext -layout`:
page N's last line is running text that does not end a sentence (. : ; ! ?
or a closing bracket) and page N+1 starts with a float (its first line is not
running text in lower case; a caption "Figure K:", "Table K:" on the page).
Prints one line per break found and "PDF: N float splits"; exit 0 (a report,
not a test: the article's floats move with its text).  Standard library and
poppler's pdftotext."""
import re
import subprocess
import sys

CAP = re.compile(r'\s*(Figure|Table) \d+:')


def lines(page):
    L = [l for l in page.split('\n') if l.strip()]
    if L and re.fullmatch(r'\s*\d+\s*', L[-1]):  # the page number
        L = L[:-1]
    return L


def prose(l):
    """A line of running text: words, no table gaps."""
    return len(re.findall(r'[A-Za-z]{2,}', l)) >= 5 and '   ' not in l.strip()


def splits(pdf):
    pages = subprocess.run(['pdftotext', '-layout', pdf, '-'], capture_output=True, text=True,
                           check=True).stdout.split('\f')
    out = []
    for i in range(len(pages) - 1):
        a, b = lines(pages[i]), lines(pages[i + 1])
        if not a or not b or not prose(a[-1]) or re.search(r'[.:;!?)\]]$', a[-1].strip()):
            continue
        # the sentence goes on at the top of the next page, unless a float stands there
        if prose(b[0]) and re.match(r'\s*[a-z(0-9$]', b[0]):
            continue
        cap = next((l for l in b if CAP.match(l)), None)
        if cap is None:
            continue
        out.append('%s: pages %d-%d: "...%s" | %s at the top of page %d' % (
            pdf, i + 1, i + 2, a[-1].strip()[-40:], CAP.match(cap).group(0).strip(), i + 2))
    return out


def main(argv):
    for pdf in argv[1:]:
        s = splits(pdf)
        for l in s:
            print(l)
        print('%s: %d float splits' % (pdf, len(s)))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
