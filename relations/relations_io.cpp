#include "relations/relations_io.hpp"
