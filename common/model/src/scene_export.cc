namespace cograsp {}
