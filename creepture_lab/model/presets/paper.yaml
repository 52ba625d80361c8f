# The paper's Creepture (the defaults): Table 1 (CPG) and Table 2 (GA) exactly as written,
# on the body as the original program built it (model.md). Leave every key at its default.
{}
