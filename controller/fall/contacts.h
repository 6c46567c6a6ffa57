#pragma once
// The contacts of a control tick as the fall controller's stages read them: which carry a load,
// the robot body each names, and the loaded ones as the whole-body QP's support contacts.
#include <string>
#include <vector>

#include "controller/wbc/whole_body_qp.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

/// A contact carrying more than 1 N (lighter ones are not counted anywhere).
bool Loaded(const ContactSample& c);

/// The name of the contact's robot body; nullptr when it names none.
const std::string* ContactBody(const SensorReadings& s, const ContactSample& c);

/// The loaded contacts grouped per robot body that the model has a frame for: up to three
/// representative points each (the largest triangle), their mean normal, friction μ.
std::vector<wbc::SupportContact> SupportContacts(const SensorReadings& s, const RobotModel& model,
                                                 double friction);

}  // namespace ukemi::fall
