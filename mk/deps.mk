# make deps: the project's Debian packages. Quick when all are installed.
DEB_PACKAGES := make g++ gcc-avr avr-libc binutils-avr avrdude simavr libsimavr-dev \
  libelf-dev libode-dev libeigen3-dev googletest libgtest-dev clang libclang-rt-dev \
  gnuplot-nox libpng-dev

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; \
	  done); \
	if [ -z "$$missing" ]; then echo "deps: all installed"; exit 0; fi; \
	if [ "$$(id -u)" = 0 ]; then \
	  echo "deps: installing" $$missing; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get update -qq && apt-get install -y -qq --no-install-recommends $$missing >/dev/null \
	    || { echo "deps: apt-get failed" >&2; exit 1; }; \
	else \
	  echo "deps: missing packages; run as root:"; \
	  echo "  apt-get install -y $$missing"; exit 1; \
	fi

.PHONY: deps

# make deps-bench: what only `make bench` needs (OpenCV, the reference the
# shape-based vision is measured against; docs/shape_vision.md). `make test`
# never asks for it.
BENCH_DEB_PACKAGES := libopencv-dev

deps-bench:
	@$(MAKE) --no-print-directory deps DEB_PACKAGES="$(BENCH_DEB_PACKAGES)"

.PHONY: deps-bench
