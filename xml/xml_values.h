// Strict reading of XML input documents with tinyxml2, shared by the model and study readers.
//
// Every failure throws ankle::InputError naming the document and the line of the
// offending element, so that a user can go straight to the mistake. Nothing is
// guessed: an attribute that is not exactly a value of its type is an error, and
// so is an attribute or child element that the reader does not know (a typo must
// not silently fall back to a default).
#pragma once

#include <tinyxml2.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace ankle::xml {

// Input files larger than this are refused before they are read.
constexpr long long kMaxInputBytes = 16LL * 1024 * 1024;

// The names a reader accepts for an element's attributes or children.
using Names = std::initializer_list<const char*>;

// --- Documents -------------------------------------------------------------

// The whole content of a text file. Refuses, with InputError(path, 0, ...), a path
// that does not exist, is a directory or another non-regular file, cannot be read,
// or is larger than kMaxInputBytes.
std::string readInputFile(const std::string& path);

// Parses `text` into `doc` and returns its single root element, which must be
// called `root_name`. `file` names the document in messages. Refuses text with NUL
// bytes (a binary file), empty text, malformed XML (with tinyxml2's line number),
// more than one root element and a root element with another name.
const tinyxml2::XMLElement& parseDocument(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file,
                                          const char* root_name);

// --- Errors ----------------------------------------------------------------

// "<name>", for messages.
std::string tag(const tinyxml2::XMLElement& element);

// Throws InputError(file, element's line, what).
[[noreturn]] void fail(const std::string& file, const tinyxml2::XMLElement& element, const std::string& what);

// --- Structure -------------------------------------------------------------

// Fails on an attribute whose name is not in `known`.
void checkAttributes(const std::string& file, const tinyxml2::XMLElement& element, Names known);
// The same, for names that come from a description's specs.
void checkAttributes(const std::string& file, const tinyxml2::XMLElement& element,
                     const std::vector<std::string>& known);

// Fails on a child element whose name is not in `known`, and on non-blank text
// inside `element` (comments are allowed anywhere).
void checkChildren(const std::string& file, const tinyxml2::XMLElement& element, Names known);

// The one child called `name`; fails if there is none or more than one.
const tinyxml2::XMLElement& requiredChild(const std::string& file, const tinyxml2::XMLElement& parent,
                                          const char* name);

// The child called `name`, or nullptr; fails if there is more than one.
const tinyxml2::XMLElement* optionalChild(const std::string& file, const tinyxml2::XMLElement& parent,
                                          const char* name);

// All children called `name`, in document order.
std::vector<const tinyxml2::XMLElement*> children(const tinyxml2::XMLElement& parent, const char* name);

// --- Attribute values ------------------------------------------------------

bool hasAttribute(const tinyxml2::XMLElement& element, const char* name);

// A required string must not be empty; an optional one may be.
std::string requiredString(const std::string& file, const tinyxml2::XMLElement& element, const char* name);
std::string optionalString(const std::string& file, const tinyxml2::XMLElement& element, const char* name,
                           const std::string& fallback);

// A finite decimal number, written in full: no surrounding blanks, no units, no
// hexadecimal, no nan or inf, nothing that overflows or underflows a double.
double requiredDouble(const std::string& file, const tinyxml2::XMLElement& element, const char* name);
double optionalDouble(const std::string& file, const tinyxml2::XMLElement& element, const char* name, double fallback);

// A decimal integer that fits an int.
int requiredInt(const std::string& file, const tinyxml2::XMLElement& element, const char* name);
int optionalInt(const std::string& file, const tinyxml2::XMLElement& element, const char* name, int fallback);

// The root's optional `version` attribute must be the one this program reads.
void checkFormatVersion(const std::string& file, const tinyxml2::XMLElement& root, int supported);

// Exactly "true" or "false".
bool optionalBool(const std::string& file, const tinyxml2::XMLElement& element, const char* name, bool fallback);

}  // namespace ankle::xml
