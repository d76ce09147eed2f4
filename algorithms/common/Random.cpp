#include "algorithms/common/Random.h"
