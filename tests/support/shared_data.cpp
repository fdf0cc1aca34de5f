// (tests/support is header-mostly; this file keeps the support library non-empty.)
#include "tests/support/shared_data.h"
