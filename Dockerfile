# Multi-stage: the build stage compiles the generated model (cffi, gcc); the runtime image has
# neither sympy nor a compiler. Build: docker build --network host -t crane-loadchart .
FROM python:3.12-slim AS build
RUN apt-get update \
 && apt-get install -y --no-install-recommends gcc libc6-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# portable build: the image may run on another CPU than the one that built it; --with-v3 adds
# the x86-64-v3 build (AVX2, FMA) that model/native/loader.py loads where the CPU has them
ENV CRANE_NATIVE_CFLAGS=-funroll-loops
COPY pyproject.toml constraints.txt README.md ./
COPY model ./model
COPY app ./app
RUN python -m venv /opt/venv \
 && /opt/venv/bin/pip install --no-cache-dir --disable-pip-version-check -c constraints.txt cffi setuptools \
 && /opt/venv/bin/python -m model.native.build --with-v3 \
 && /opt/venv/bin/pip install --no-cache-dir --disable-pip-version-check -c constraints.txt . \
 && rm -rf /opt/venv/lib/python3.12/site-packages/model/tests \
 && /opt/venv/bin/python -c "import model.native.loader, app.main"

FROM python:3.12-slim
COPY --from=build /opt/venv /opt/venv
RUN useradd --system --uid 10001 --no-create-home crane
USER crane
WORKDIR /tmp
ENV PATH=/opt/venv/bin:$PATH \
    PYTHONDONTWRITEBYTECODE=1 \
    MPLCONFIGDIR=/tmp/matplotlib \
    CRANE_HOST=0.0.0.0 \
    CRANE_PORT=8000
# Binding 0.0.0.0 needs API keys: give CRANE_API_KEYS (comma-separated, >= 16 characters each) at
# `docker run -e ...`, or CRANE_ALLOW_OPEN=1 behind an authenticating proxy; without either the
# service refuses to start. Test-only code (api_tests/) is not copied into the image.
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
  CMD ["python", "-c", "import os, sys, urllib.request; url = 'http://127.0.0.1:%s/healthz' % os.environ.get('CRANE_PORT', '8000'); sys.exit(0 if urllib.request.urlopen(url, timeout=4).status == 200 else 1)"]
CMD ["python", "-m", "app"]
