# asm-motion (grasps, placements, ConCERRT) is not built yet; see docs/architecture.md.
