# The README's two commands. `make demo` and `make test` install what is missing
# (Debian 12, as root; otherwise they print the apt line), configure, build, then run.
BUILD   ?= build
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
DEB_PKGS = cmake make gcc g++ pkg-config libtinygltf-dev nlohmann-json3-dev libstb-dev liblapacke-dev libopenblas-dev \
           libcjson-dev libopencv-dev libcmocka-dev
# node and npm may come from elsewhere (NodeSource's nodejs bundles npm and conflicts
# with Debian's npm package): only when the commands are missing are Debian's installed
NODE_PKGS = nodejs npm
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DMC_WERROR=ON

.PHONY: all deps configure build tools demo test clean

all: build

deps:
	@missing=""; for p in $(DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then missing="$$missing $(NODE_PKGS)"; fi; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	  else \
	    echo "morphcam needs these Debian packages; run as root:"; \
	    echo "  apt-get install -y --no-install-recommends$$missing"; exit 1; \
	  fi; \
	fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

tools/node_modules/gltf-validator/package.json: tools/package.json tools/package-lock.json
	cd tools && npm ci --no-audit --no-fund --loglevel=error

tools: deps tools/node_modules/gltf-validator/package.json

demo: build
	./$(BUILD)/app/morphcam demo -o out/demo

test: build tools
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) out
