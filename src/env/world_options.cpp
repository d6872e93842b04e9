#include "selfmodel/env/world_options.hpp"

#include "selfmodel/core/error.hpp"

namespace selfmodel {

void WorldOptions::validate_worlds(const std::string& section) const {
  if (threads < 1)
    throw ConfigError(section + ".threads: expected an integer >= 1, found " + std::to_string(threads));
  physics.validate();
}

}  // namespace selfmodel
