/* test_trip.c: placeholder */
#include "rs_test.h"
START_TEST(test_nothing) { ck_assert(1); }
END_TEST
int main(void) { Suite *s = suite_create("trip"); TCase *tc = tcase_create("x"); tcase_add_test(tc, test_nothing); suite_add_tcase(s, tc); return rs_test_main(s); }
