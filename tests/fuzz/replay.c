/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_replay FILE|DIR...: run every file given (and every file of each
 * folder given, in name order, except dot files and README*) through
 * LLVMFuzzerTestOneInput, as the fuzzer would.  Built with the normal
 * compiler so that the seed corpus and the fixed crashers of
 * tests/fuzz/crashes/ are replayed by every test run, under ASan in the
 * sanitizer build.  Each name is printed before it runs, so a crash names
 * its input.  Exit status: 0 all ran, 99 a file could not be read. */
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Read `path` into a heap buffer of exactly its size (so that ASan sees a
 * read past the end, as under libFuzzer) and run it.  Returns 0, or -1
 * with a message when the file cannot be read. */
static int replay_file(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f) {
		fprintf(stderr, "fuzz_replay: %s: %s\n", path, strerror(errno));
		return -1;
	}
	struct stat st;
	if (fstat(fileno(f), &st) != 0 || st.st_size < 0) {
		fprintf(stderr, "fuzz_replay: %s: cannot stat\n", path);
		fclose(f);
		return -1;
	}
	size_t size = (size_t)st.st_size;
	uint8_t *data = malloc(size ? size : 1);
	if (!data || fread(data, 1, size, f) != size) {
		fprintf(stderr, "fuzz_replay: %s: cannot read\n", path);
		free(data);
		fclose(f);
		return -1;
	}
	fclose(f);
	printf("replay %s (%zu bytes)\n", path, size);
	fflush(stdout);
	LLVMFuzzerTestOneInput(data, size);
	free(data);
	return 0;
}

static int skip_entry(const struct dirent *e)
{
	return e->d_name[0] != '.' && strncmp(e->d_name, "README", 6) != 0;
}

/* Replay each regular file of folder `dir` in name order.  Returns the
 * number replayed, or -1 on a read error. */
static int replay_dir(const char *dir)
{
	struct dirent **names;
	int n = scandir(dir, &names, skip_entry, alphasort), count = 0;
	if (n < 0) {
		fprintf(stderr, "fuzz_replay: %s: %s\n", dir, strerror(errno));
		return -1;
	}
	for (int i = 0; i < n; i++) {
		size_t len = strlen(dir) + strlen(names[i]->d_name) + 2;
		char *path = malloc(len);
		struct stat st;
		if (!path) {
			count = -1;
		} else {
			snprintf(path, len, "%s/%s", dir, names[i]->d_name);
			if (count >= 0 && stat(path, &st) == 0 && S_ISREG(st.st_mode))
				count = replay_file(path) == 0 ? count + 1 : -1;
		}
		free(path);
		free(names[i]);
	}
	free(names);
	return count;
}

int main(int argc, char **argv)
{
	int total = 0;

	for (int i = 1; i < argc; i++) {
		struct stat st;
		int n;
		if (stat(argv[i], &st) == 0 && S_ISDIR(st.st_mode))
			n = replay_dir(argv[i]);
		else
			n = replay_file(argv[i]) == 0 ? 1 : -1;
		if (n < 0)
			return 99;
		total += n;
	}
	printf("replayed %d inputs\n", total);
	return 0;
}
