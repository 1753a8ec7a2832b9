#pragma once
// Symbol visibility for the framework's public types. Plugins are built with
// hidden visibility; the framework's classes keep default visibility so that
// their type information is shared across the plugin boundary.
#define TAUT_API __attribute__((visibility("default")))
