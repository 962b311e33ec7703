/* cli.h -- subcommands of build/slewvop.
 * Contract: sv_cli_main parses argv, runs one command, prints its output
 * (all or nothing) and returns the process exit status: 0 success, 1 error
 * (one line "slewvop: ..." on stderr), and for `check` 1 when a printed
 * number is UNEXPLAINED.  Usage errors also return 1 (after the message). */
#ifndef SV_CLI_H
#define SV_CLI_H
int sv_cli_main(int argc, char **argv);
#endif
