// Placeholder until contact detection lands.
namespace asmplan::relations {}
