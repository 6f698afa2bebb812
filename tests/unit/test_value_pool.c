/* SPDX-License-Identifier: GPL-3.0-or-later
 * The per-thread value blocks (value_pool.h): a freed block is handed out
 * again for its class only, zeroed when asked, never twice; a class keeps
 * a bounded number; blocks freed on another thread go to that thread's
 * cache; too large a block is an ordinary one.  (Under ASan the tests also
 * check that nothing leaks, drained or not.) */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "value.h"
#include "value_pool.h"

static void classes(void)
{
	uint8_t c64, c65, c512, big;
	void *a = isd_pool_alloc(64, 0, &c64);
	void *b = isd_pool_alloc(65, 0, &c65);
	void *c = isd_pool_alloc(512, 0, &c512);
	void *d = isd_pool_alloc(513, 0, &big);
	ok(a && b && c && d, "four blocks");
	is_int(c64, 1, "64 bytes: the first class");
	is_int(c65, 2, "65 bytes: the second");
	is_int(c512, 4, "512 bytes: the last");
	is_int(big, 0, "513 bytes: not kept");
	memset(a, 0xab, 64);
	memset(b, 0xab, 65);
	memset(c, 0xab, 512);
	memset(d, 0xab, 513);
	isd_pool_free(a, c64);
	isd_pool_free(b, c65);
	isd_pool_free(c, c512);
	isd_pool_free(d, big);
	uint8_t k;
	void *a2 = isd_pool_alloc(40, 1, &k);
	ok(a2 == a && k == c64, "a block of the first class comes back for 40 bytes");
	int zero = 1;
	for (size_t i = 0; i < 40; ++i)
		zero &= ((unsigned char *)a2)[i] == 0;
	ok(zero, "zeroed when asked");
	void *a3 = isd_pool_alloc(40, 0, &k);
	ok(a3 != a2, "never the same block twice");
	void *b2 = isd_pool_alloc(100, 0, &k);
	ok(b2 == b && k == c65, "the second class's block for 100 bytes");
	isd_pool_free(a2, c64);
	isd_pool_free(a3, c64);
	isd_pool_free(b2, c65);
	isd_pool_free(NULL, c64);
	isd_pool_drain();
	ok(isd_pool_here.head[0] == NULL && isd_pool_here.n[0] == 0, "drained");
}

static void bounded(void)
{
	enum { N = ISD_POOL_KEEP + 8 };
	void *v[N];
	uint8_t k = 0;
	for (size_t i = 0; i < N; ++i)
		v[i] = isd_pool_alloc(128, 0, &k);
	for (size_t i = 0; i < N; ++i)
		isd_pool_free(v[i], k);
	is_int((long)isd_pool_here.n[k - 1], ISD_POOL_KEEP, "a class keeps at most ISD_POOL_KEEP blocks");
	isd_pool_drain();
}

/* The index of the class of a record of four fields. */
static unsigned record_class(void)
{
	size_t size = sizeof(struct isd_record) + 4 * (sizeof(struct isd_value) + sizeof(char *));
	unsigned c = 0;
	while (size > ((size_t)64 << c))
		++c;
	return c;
}

/* A worker makes records and frees those of the main thread. */
struct handoff {
	struct isd_value made[8];
	struct isd_value to_free[8];
	unsigned kept_after;
};

static void *worker(void *p)
{
	struct handoff *h = p;
	for (size_t i = 0; i < 8; ++i)
		isd_val_unref(h->to_free[i]);
	h->kept_after = isd_pool_here.n[record_class()];
	for (size_t i = 0; i < 8; ++i) {
		struct isd_record *r = isd_record_new_static_keys(4);
		if (r)
			for (size_t j = 0; j < 4; ++j)
				isd_record_set(r, j, "x", isd_val_num((double)(i * 4 + j), ISD_DIM_NONE));
		h->made[i] = r ? isd_val_record(r) : isd_val_none();
	}
	isd_pool_drain();
	return NULL;
}

static void threads(void)
{
	struct handoff h;
	for (size_t i = 0; i < 8; ++i) {
		struct isd_record *r = isd_record_new_static_keys(4);
		h.to_free[i] = r ? isd_val_record(r) : isd_val_none();
	}
	pthread_t t;
	if (!ok(pthread_create(&t, NULL, worker, &h) == 0, "a worker thread"))
		return;
	pthread_join(t, NULL);
	is_int((long)h.kept_after, 8, "the records freed there went to the worker's cache");
	is_int((long)isd_pool_here.n[record_class()], 0, "not to this thread's");
	int right = 1;
	for (size_t i = 0; i < 8; ++i) {
		const struct isd_record *r = (const struct isd_record *)h.made[i].u.o;
		for (size_t j = 0; right && h.made[i].kind == ISD_V_RECORD && j < 4; ++j)
			right &= r->v[j].kind == ISD_V_NUM && r->v[j].u.q.x == (double)(i * 4 + j);
		right &= h.made[i].kind == ISD_V_RECORD;
	}
	ok(right, "the worker's records hold their values here");
	for (size_t i = 0; i < 8; ++i)
		isd_val_unref(h.made[i]);
	is_int((long)isd_pool_here.n[record_class()], 8, "freed here, kept here");
	isd_pool_drain();
}

/* Under AddressSanitizer a kept block is poisoned (all but its link) until
 * handed out again,
 * so a use after the last drop is still caught; elsewhere nothing to see. */
static void poisoned(void)
{
#ifdef ISD_POOL_ASAN
	uint8_t k = 0;
	char *p = isd_pool_alloc(100, 0, &k);
	isd_pool_free(p, k);
	ok(!__asan_address_is_poisoned(p) && __asan_address_is_poisoned(p + sizeof(void *)) &&
	       __asan_address_is_poisoned(p + 127),
	   "a kept block is poisoned after its link, to its last byte");
	char *q = isd_pool_alloc(100, 0, &k);
	ok(q == p && !__asan_address_is_poisoned(q) && !__asan_address_is_poisoned(q + 127),
	   "handed out again, the block is usable");
	isd_pool_free(q, k);
	isd_pool_drain();
#endif
}

int main(void)
{
	classes();
	bounded();
	threads();
	poisoned();
	return done_testing();
}
