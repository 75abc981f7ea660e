// Placeholder until the sequencing module lands.
namespace asmplan::sequencing {}
