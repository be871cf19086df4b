# The package carries a native library (the widgets' attribute checks, built from crates/cspace-py), so its wheel
# is tagged for the platform it was built on, not "any".
from setuptools import setup
from setuptools.dist import Distribution


class BinaryDistribution(Distribution):
    def has_ext_modules(self):
        return True


setup(distclass=BinaryDistribution)
