/* peak_rss COMMAND [ARG]...: run COMMAND with its output discarded and
 * print its peak resident set size in kilobytes (getrusage of the child).
 * Exit status: COMMAND's, or 99 when it cannot run.  For the memory test
 * and bench/bench_memory.sh, which compare the figures of runs made one
 * after the other.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <fcntl.h>
#include <stdio.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: peak_rss COMMAND [ARG]...\n");
		return 99;
	}
	pid_t pid = fork();
	if (pid < 0) {
		perror("peak_rss: fork");
		return 99;
	}
	if (pid == 0) {
		int null = open("/dev/null", O_WRONLY);
		if (null >= 0)
			dup2(null, STDOUT_FILENO);
		execvp(argv[1], argv + 1);
		perror("peak_rss: exec");
		_exit(99);
	}
	int status;
	if (waitpid(pid, &status, 0) != pid) {
		perror("peak_rss: waitpid");
		return 99;
	}
	struct rusage ru;
	if (getrusage(RUSAGE_CHILDREN, &ru) != 0) {
		perror("peak_rss: getrusage");
		return 99;
	}
	printf("%ld\n", ru.ru_maxrss); /* kilobytes on Linux */
	return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
