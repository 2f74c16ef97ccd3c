// A shared library without the plugin entry symbol.
extern "C" int not_a_plugin() { return 42; }
