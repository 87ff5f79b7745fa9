# studies: targets are listed explicitly (no file(GLOB)).
