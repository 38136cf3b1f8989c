# Thin wrapper over scripts/dojo, which does the real work.
.PHONY: run test bench build
run test bench build:
	bash scripts/dojo $@
