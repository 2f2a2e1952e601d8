// A learner of this program's own: a (1+1) evolution strategy with the 1/5 success rule, written
// against laylearn's ask/tell interface (learn/learner.hpp). Each iteration asks for the parent
// and one child; both are scored on fresh trials (the scores are noisy, so the parent's old score
// is not trusted), and the child replaces the parent when it scores higher. The step grows after
// a success and shrinks after a failure, balancing at one success in five.
#pragma once

namespace example {

// Registers "one_plus_one" with laylearn's learner registry.
void register_one_plus_one();

}  // namespace example
