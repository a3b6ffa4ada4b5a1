#include "turbinenav/gstturbinenavattitude.h"

#include <math.h>

GstEvent* gst_turbine_nav_attitude_event_new(gdouble roll_deg, gdouble pitch_deg) {
  g_return_val_if_fail(isfinite(roll_deg) && isfinite(pitch_deg), NULL);
  GstStructure* s = gst_structure_new(GST_TURBINE_NAV_ATTITUDE_EVENT_NAME, "roll", G_TYPE_DOUBLE,
                                      roll_deg, "pitch", G_TYPE_DOUBLE, pitch_deg, NULL);
  return gst_event_new_custom(GST_EVENT_CUSTOM_UPSTREAM, s);
}

gboolean gst_turbine_nav_attitude_event_parse(GstEvent* event, gdouble* roll_deg,
                                              gdouble* pitch_deg) {
  g_return_val_if_fail(GST_IS_EVENT(event), FALSE);
  if (GST_EVENT_TYPE(event) != GST_EVENT_CUSTOM_UPSTREAM) return FALSE;
  const GstStructure* s = gst_event_get_structure(event);
  if (s == NULL || !gst_structure_has_name(s, GST_TURBINE_NAV_ATTITUDE_EVENT_NAME)) return FALSE;
  gdouble roll = NAN, pitch = NAN;
  if (!gst_structure_get_double(s, "roll", &roll) ||
      !gst_structure_get_double(s, "pitch", &pitch) || !isfinite(roll) || !isfinite(pitch))
    return FALSE;
  if (roll_deg) *roll_deg = roll;
  if (pitch_deg) *pitch_deg = pitch;
  return TRUE;
}
