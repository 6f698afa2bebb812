# SPDX-License-Identifier: GPL-3.0-or-later
# textmate_check.py DIR BUILTINS KEYWORDS UNITS: the TextMate grammar and the
# VS Code manifest in DIR (editors/textmate) are valid JSON that fit
# together, and the grammar's rules, run with Python's re (close enough to
# Oniguruma for these patterns), take every builtin, keyword and unit
# symbol of the lists as isd's lexer does.
import json
import os
import re
import sys

tm_dir, builtins_file, keywords_file, units_file = sys.argv[1:5]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def load(name):
    with open(os.path.join(tm_dir, name), encoding="utf-8") as f:
        return json.load(f)


def lines(path):
    with open(path, encoding="utf-8") as f:
        return [l.rstrip("\n") for l in f if l.strip()]


grammar = load("isd.tmLanguage.json")
manifest = load("package.json")
config = load("language-configuration.json")
builtins = lines(builtins_file)
keywords = [l.split("\t") for l in lines(keywords_file)]
reserved = [k[0] for k in keywords if len(k) == 1]
ranged = [k[0] for k in keywords if len(k) > 1]
units = lines(units_file)
repo = grammar["repository"]

check(grammar["scopeName"] == "source.isd", "scopeName is not source.isd")
lang = manifest["contributes"]["languages"][0]
gram = manifest["contributes"]["grammars"][0]
check(lang["id"] == "isd" and ".isd" in lang["extensions"], "package.json: no language isd for .isd")
check(gram["language"] == "isd" and gram["scopeName"] == grammar["scopeName"],
      "package.json: the grammar's language or scopeName does not match")
for path in (gram["path"], lang["configuration"]):
    check(os.path.isfile(os.path.join(tm_dir, path)), "package.json names a missing file " + path)
check(config["comments"]["lineComment"] == "#", "language-configuration: comments are not '#'")
for first in (lang["firstLine"], grammar["firstLineMatch"]):
    check(re.search(first, "#!/usr/bin/env isd") and re.search(first, "#!/usr/local/bin/isd -")
          and not re.search(first, "#!/bin/sh"), "first-line pattern " + first)

builtin = re.compile(repo["builtin"]["match"])
for b in builtins:
    check(builtin.fullmatch(b), "builtin %s not highlighted" % b)
    check(not builtin.search(b + "x"), "builtin rule takes part of the name %sx" % b)
keyword = re.compile(repo["keyword"]["match"])
for k in reserved:
    check(keyword.fullmatch(k), "keyword %s not highlighted" % k)
ranged_rule = re.compile(repo["range"]["patterns"][0]["match"])
for k in ranged:
    check(ranged_rule.fullmatch(k), "range keyword %s not highlighted after '..'" % k)
    check(not keyword.search(k) and not re.fullmatch(repo["range"]["begin"], k),
          "%s is a keyword outside a range" % k)

number = re.compile(repo["number"]["match"])
known = re.compile(repo["unit"]["patterns"][0]["match"])
unknown = re.compile(repo["unit"]["patterns"][1]["match"])
unit_op = re.compile(repo["unit"]["patterns"][2]["match"])


def number_unit(text):
    m = number.match(text)
    return (m.group(1), m.group(2)) if m else None


for u in units:
    check(number_unit("1 " + u) == ("1", u), "1 %s: the unit is not taken" % u)
    if not re.match(r"[eE][-+]?\d", u):  # else an exponent, as in isd
        check(number_unit("2" + u) == ("2", u), "2%s: the unit is not taken" % u)
    check(known.fullmatch(u), "unit %s not highlighted" % u)
for k in reserved + ranged:
    check(number_unit("1 " + k) == ("1", None), "1 %s: a keyword taken as a unit" % k)
cases = {
    "19 kN/m": ("19", "kN/m"), "19kN/m": ("19", "kN/m"), "19 kN / m": ("19", "kN"), "2436 kg*m^2": ("2436", "kg*m^2"),
    "3 kg*2": ("3", "kg"), "5e-7 m^3": ("5e-7", "m^3"), "1.5E3\tdeg": ("1.5E3", "deg"),
    "1..2": ("1", None), ".5 s": (".5", "s"), "2e": ("2", "e"), "45 %": ("45", "%"),
    "3 furlong": ("3", "furlong"),
}
for text, want in cases.items():
    check(number_unit(text) == want, "%s: got %s, want %s" % (text, number_unit(text), want))
check(not known.fullmatch("furlong") and unknown.fullmatch("furlong"), "unknown unit not marked")
check(unit_op.fullmatch("^2") and unit_op.fullmatch("/") and unit_op.fullmatch("^-1.5"),
      "unit operators")
conv = re.match(repo["conversion"]["match"], "in kN/m")
check(conv and conv.group(2) == "kN/m", "x in kN/m: the unit is not taken")
check(re.fullmatch(repo["comment"]["match"], "# note"), "comment")
esc = re.compile(repo["string"]["patterns"][0]["match"])
check(all(esc.fullmatch(e) for e in ('\\"', "\\\\", "\\n", "\\t")) and not esc.fullmatch("\\q"),
      "string escapes")

if failures:
    print("editors/textmate is wrong (run scripts/geneditors if a list is stale):")
    for f in failures[:40]:
        print("  " + f)
    sys.exit(1)
print("TextMate grammar: %d builtins, %d keywords, %d unit symbols as the lexer takes them"
      % (len(builtins), len(reserved) + len(ranged), len(units)))
