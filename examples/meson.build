# numbered examples, compiled by the build
