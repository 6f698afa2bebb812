#!/bin/sh
# A pager for the tests: appends what it reads to the file $1.
# SPDX-License-Identifier: GPL-3.0-or-later
cat >> "$1"
