// The contacts of one experiment as a JSON array: where and how the robot
// touched the true world, and whether the learned map or the plan knew.
#pragma once

#include "port_posix/firmware/experiment.h"
#include "port_posix/output/json_writer.h"

namespace safepath::posix {

inline const char* to_string(LearnedClass c) {
  switch (c) {
    case LearnedClass::free:
      return "free";
    case LearnedClass::uncertain:
      return "uncertain";
    case LearnedClass::obstacle:
      return "obstacle";
  }
  return "unknown";
}

inline void write_contact(JsonWriter& j, const ContactReport& c) {
  j.begin_object().key("time_s").value(c.time_s, 1);
  j.key("at_m").begin_array().value(c.at.x, 3).value(c.at.y, 3).end_array();
  j.key("touched_m").begin_array().value(c.touched.x, 3).value(c.touched.y, 3).end_array();
  j.key("heading_deg").value(c.heading_deg, 1).key("speed_mm_s").value(c.speed_mm_s, 0);
  j.key("bearing_deg").value(c.bearing_deg, 1).key("learned").value(to_string(c.learned));
  j.key("was_obstacle").value(c.was_obstacle).key("plan_crossed").value(c.plan_crossed).end_object();
}

inline void write_contacts(JsonWriter& j, const std::vector<ContactReport>& contacts) {
  j.key("contacts").begin_array();
  for (const ContactReport& c : contacts) write_contact(j, c);
  j.end_array();
}

}  // namespace safepath::posix
