/* The vehicle's attitude, sent upstream to turbinenav (mavlinksink sends it
 * from the autopilot's ATTITUDE messages) so that the tower is searched along
 * the world's vertical as the camera sees it.
 */
#ifndef GST_TURBINE_NAV_ATTITUDE_H
#define GST_TURBINE_NAV_ATTITUDE_H

#include <gst/gst.h>

G_BEGIN_DECLS

/* Name of the custom upstream event's structure. */
#define GST_TURBINE_NAV_ATTITUDE_EVENT_NAME "turbinenav-attitude"

/* Roll positive = right side down, pitch positive = nose up, degrees. */
GstEvent* gst_turbine_nav_attitude_event_new(gdouble roll_deg, gdouble pitch_deg);

/* TRUE, with the angles, when `event` is an attitude event. */
gboolean gst_turbine_nav_attitude_event_parse(GstEvent* event, gdouble* roll_deg,
                                              gdouble* pitch_deg);

G_END_DECLS

#endif /* GST_TURBINE_NAV_ATTITUDE_H */
