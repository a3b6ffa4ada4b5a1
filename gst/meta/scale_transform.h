/* Shared by the metas: the factors a "gst-video-scale" transform applies. */
#ifndef TURBINENAV_SCALE_TRANSFORM_H
#define TURBINENAV_SCALE_TRANSFORM_H

#include <gst/video/video.h>

G_BEGIN_DECLS

/* Output pixels per input pixel along x and y; FALSE when the sizes are unusable. */
gboolean turbinenav_scale_factors(const GstVideoMetaTransform* trans, gdouble* sx, gdouble* sy);

G_END_DECLS

#endif
