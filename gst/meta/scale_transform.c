#include "scale_transform.h"

gboolean turbinenav_scale_factors(const GstVideoMetaTransform* trans, gdouble* sx, gdouble* sy) {
  const gint iw = GST_VIDEO_INFO_WIDTH(trans->in_info);
  const gint ih = GST_VIDEO_INFO_HEIGHT(trans->in_info);
  const gint ow = GST_VIDEO_INFO_WIDTH(trans->out_info);
  const gint oh = GST_VIDEO_INFO_HEIGHT(trans->out_info);
  if (iw <= 0 || ih <= 0 || ow <= 0 || oh <= 0) return FALSE;
  *sx = (gdouble)ow / iw;
  *sy = (gdouble)oh / ih;
  return TRUE;
}
