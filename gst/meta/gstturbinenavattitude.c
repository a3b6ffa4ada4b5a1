#include "turbinenav/gstturbinenavattitude.h"

#include <math.h>

GstEvent* gst_turbine_nav_attitude_event_new(gdouble roll_deg, gdouble pitch_deg,
                                             gdouble yaw_rate_dps) {
  g_return_val_if_fail(isfinite(roll_deg) && isfinite(pitch_deg), NULL);
  GstStructure* s = gst_structure_new(GST_TURBINE_NAV_ATTITUDE_EVENT_NAME, "roll", G_TYPE_DOUBLE,
                                      roll_deg, "pitch", G_TYPE_DOUBLE, pitch_deg, NULL);
  if (isfinite(yaw_rate_dps)) gst_structure_set(s, "yaw-rate", G_TYPE_DOUBLE, yaw_rate_dps, NULL);
  return gst_event_new_custom(GST_EVENT_CUSTOM_UPSTREAM, s);
}

gboolean gst_turbine_nav_attitude_event_parse(GstEvent* event, gdouble* roll_deg,
                                              gdouble* pitch_deg, gdouble* yaw_rate_dps) {
  g_return_val_if_fail(GST_IS_EVENT(event), FALSE);
  if (GST_EVENT_TYPE(event) != GST_EVENT_CUSTOM_UPSTREAM) return FALSE;
  const GstStructure* s = gst_event_get_structure(event);
  if (s == NULL || !gst_structure_has_name(s, GST_TURBINE_NAV_ATTITUDE_EVENT_NAME)) return FALSE;
  gdouble roll = NAN, pitch = NAN, yaw_rate = NAN;
  if (!gst_structure_get_double(s, "roll", &roll) ||
      !gst_structure_get_double(s, "pitch", &pitch) || !isfinite(roll) || !isfinite(pitch))
    return FALSE;
  if (!gst_structure_get_double(s, "yaw-rate", &yaw_rate) || !isfinite(yaw_rate)) yaw_rate = NAN;
  if (roll_deg) *roll_deg = roll;
  if (pitch_deg) *pitch_deg = pitch;
  if (yaw_rate_dps) *yaw_rate_dps = yaw_rate;
  return TRUE;
}
