#include "relations/part_graph.hpp"
