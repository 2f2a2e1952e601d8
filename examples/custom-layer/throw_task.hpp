// A task of this program's own: throw a ball at a target on flat ground. A policy is a release
// angle (deg) and speed (m/s); each trial's release is off by a little noise, and its value is
// minus the miss distance in metres. Given a lower layer's throw (the setting `lower:`, which a
// stack fills with the lower layer's result.yaml), the policy is instead a correction added to
// that throw.
#pragma once

namespace example {

// Registers "throw_at_target" with laylearn's task registry.
void register_throw_task();

}  // namespace example
