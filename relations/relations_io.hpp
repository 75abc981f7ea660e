#pragma once
#include "relations/relation_set.hpp"
