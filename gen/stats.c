/* stats.c - how often each stage ran: the one piece of process-wide state,
 * kept so that a test can see that no command computes anything twice.
 * Atomic, so concurrent jobs in threads do not race on it. */
#include <stdatomic.h>

#include "stats.h"

static atomic_ulong runs[TG_STAGE_COUNT];

void tg_stage_ran(tg_stage s)
{
    if (s >= 0 && s < TG_STAGE_COUNT)
        atomic_fetch_add(&runs[s], 1);
}

void tg_stage_counts(unsigned long counts[TG_STAGE_COUNT])
{
    for (int s = 0; s < TG_STAGE_COUNT; s++)
        counts[s] = atomic_load(&runs[s]);
}

const char *tg_stage_name(tg_stage s)
{
    static const char *const names[TG_STAGE_COUNT] = {
        [TG_STAGE_PARSE] = "parse",         [TG_STAGE_SURFACE] = "surface",
        [TG_STAGE_MESH] = "mesh",           [TG_STAGE_ADJACENCY] = "adjacency",
        [TG_STAGE_TOPOLOGY] = "topology",   [TG_STAGE_SHELL] = "shell",
        [TG_STAGE_THICKNESS] = "thickness", [TG_STAGE_SOLID] = "solid",
    };
    return s >= 0 && s < TG_STAGE_COUNT ? names[s] : "?";
}
