/* pov.h - what the POV-Ray writers share (write_pov.c, write_scene.c). */
#ifndef TG_POV_H
#define TG_POV_H

#include <stddef.h>

/* The POV-Ray identifier of a surface: "Toric_" + name, every character
 * that cannot appear in an identifier replaced by '_'. */
void tg_pov_ident(char *buf, size_t size, const char *name);

#endif
