/* SPDX-License-Identifier: GPL-3.0-or-later */
/* version.h -- the version of slewvop, in one place: `slewvop --version`
 * prints it, the Makefile reads it for slewvop.pc and the man page, and
 * tests/cli_package.sh fails when CITATION.cff's version or the newest entry
 * of CHANGELOG.md is another. */
#ifndef SV_VERSION_H
#define SV_VERSION_H
#define SV_VERSION "1.2.0"
#endif
