// (placeholder: filled by the geometry-garden work)
#pragma once

#include "versor/ga/ga.hpp"
