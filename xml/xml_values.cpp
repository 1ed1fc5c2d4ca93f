#include "xml/xml_values.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "model/input_error.h"

namespace ankle::xml {
namespace {

std::string joined(Names names, const char* before, const char* after) {
    std::string out;
    for (const char* n : names) {
        if (!out.empty()) out += ", ";
        out += before;
        out += n;
        out += after;
    }
    return out;
}

bool contains(Names names, const char* name) {
    for (const char* n : names)
        if (std::strcmp(n, name) == 0) return true;
    return false;
}

constexpr const char* kBlanks = " \t\n\v\f\r";

bool blank(std::string_view s) { return s.find_first_not_of(kBlanks) == std::string_view::npos; }

std::string_view trimmed(std::string_view s) {
    if (blank(s)) return {};
    s.remove_prefix(s.find_first_not_of(kBlanks));
    s.remove_suffix(s.size() - 1 - s.find_last_not_of(kBlanks));
    return s;
}

// Long pasted text would drown the message; the line number says where it is.
std::string excerpt(std::string_view s) {
    const std::size_t max = 40;
    std::string out(s.substr(0, max));
    for (char& c : out)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    return s.size() > max ? out + "..." : out;
}

std::string attributeName(const tinyxml2::XMLElement& element, const char* name) {
    return "attribute '" + std::string(name) + "' of " + tag(element);
}

// The attribute's text, or nullptr when it is absent.
const char* rawValue(const tinyxml2::XMLElement& element, const char* name) {
    const tinyxml2::XMLAttribute* a = element.FindAttribute(name);
    return a ? a->Value() : nullptr;
}

const char* requiredRaw(const std::string& file, const tinyxml2::XMLElement& element, const char* name) {
    const char* v = rawValue(element, name);
    if (!v) fail(file, element, "missing attribute '" + std::string(name) + "' on " + tag(element));
    return v;
}

// strtod and strtol skip leading blanks themselves; refusing them here keeps
// leading and trailing blanks equally wrong.
bool startsWithBlank(const char* v) { return std::isspace(static_cast<unsigned char>(v[0])) != 0; }

double parseDouble(const std::string& file, const tinyxml2::XMLElement& element, const char* name, const char* v) {
    const std::string what = attributeName(element, name);
    if (v[0] == '\0') fail(file, element, what + " is empty (expected a number)");
    if (startsWithBlank(v)) fail(file, element, what + " is not a number: '" + excerpt(v) + "'");
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(v, &end);
    const int err = errno;
    // Full consumption rejects "1.5mm" and "1,5"; strtod would also take hexadecimal,
    // which nobody writes on purpose in a model file.
    if (end == v || *end != '\0' || std::strpbrk(v, "xX"))
        fail(file, element, what + " is not a number: '" + excerpt(v) + "'");
    if (!std::isfinite(d) && err != ERANGE) fail(file, element, what + " is not a finite number: '" + excerpt(v) + "'");
    // ERANGE: overflow to ±HUGE_VAL, or underflow to zero or a denormal, which would
    // silently change the value the user wrote.
    if (err == ERANGE) fail(file, element, what + " is out of range for a double: '" + excerpt(v) + "'");
    return d;
}

int parseInt(const std::string& file, const tinyxml2::XMLElement& element, const char* name, const char* v) {
    const std::string what = attributeName(element, name);
    if (v[0] == '\0') fail(file, element, what + " is empty (expected an integer)");
    if (startsWithBlank(v)) fail(file, element, what + " is not an integer: '" + excerpt(v) + "'");
    errno = 0;
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    if (end == v || *end != '\0') fail(file, element, what + " is not an integer: '" + excerpt(v) + "'");
    if (errno == ERANGE || n < INT_MIN || n > INT_MAX)
        fail(file, element, what + " is out of range for an integer: '" + excerpt(v) + "'");
    return static_cast<int>(n);
}

bool parseBool(const std::string& file, const tinyxml2::XMLElement& element, const char* name, const char* v) {
    if (std::strcmp(v, "true") == 0) return true;
    if (std::strcmp(v, "false") == 0) return false;
    fail(file, element, attributeName(element, name) + " must be 'true' or 'false', not '" + excerpt(v) + "'");
}

// tinyxml2's error names are exact but cryptic; say what they mean.
std::string explain(tinyxml2::XMLError error) {
    switch (error) {
        case tinyxml2::XML_ERROR_PARSING_ELEMENT:
            return "a start or end tag is malformed";
        case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
            return "an attribute is malformed (values must be quoted, names must not repeat)";
        case tinyxml2::XML_ERROR_PARSING_TEXT:
            return "text is malformed or outside the root element";
        case tinyxml2::XML_ERROR_PARSING_CDATA:
            return "a CDATA section is not closed";
        case tinyxml2::XML_ERROR_PARSING_COMMENT:
            return "a comment is not closed with -->";
        case tinyxml2::XML_ERROR_PARSING_DECLARATION:
            return "the <?xml ...?> declaration is malformed";
        case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
            return "a <!...> construct is malformed";
        case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
            return "an element is not closed, or is closed by the wrong end tag";
        case tinyxml2::XML_ERROR_PARSING:
            return "the document ends before all elements are closed";
        case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
            return "elements are nested too deeply";
        default:
            return "the document cannot be parsed";
    }
}

// tinyxml2's ErrorStr() may end with a detail such as "XMLElement name=ligament"
// after the line number; keep only that detail, which the line number does not repeat.
std::string detail(const tinyxml2::XMLDocument& doc) {
    const std::string s = doc.ErrorStr() ? doc.ErrorStr() : "";
    const std::size_t at = s.find("Line number=");
    if (at == std::string::npos) return "";
    const std::size_t colon = s.find(": ", at);
    if (colon == std::string::npos) return "";
    const std::string d = s.substr(colon + 2);
    const std::string element = "XMLElement name=";
    if (d.rfind(element, 0) == 0) return " (element <" + d.substr(element.size()) + ">)";
    return " (" + d + ")";
}

}  // namespace

std::string readInputFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw InputError(path, 0, "cannot read the file: it does not exist");
    if (fs::is_directory(st)) throw InputError(path, 0, "cannot read the file: it is a directory");
    if (!fs::is_regular_file(st)) throw InputError(path, 0, "cannot read the file: it is not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    const std::string limit = " bytes; input files are limited to 16 MiB)";
    if (!ec && size > static_cast<std::uintmax_t>(kMaxInputBytes))
        throw InputError(path, 0, "the file is too large (" + std::to_string(size) + limit);

    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, std::string("cannot open the file: ") + std::strerror(errno));
    // Read in chunks and keep counting: the file may have grown since its size was taken.
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (text.size() > static_cast<std::size_t>(kMaxInputBytes))
            throw InputError(path, 0, "the file is too large (more than " + std::to_string(kMaxInputBytes) + limit);
    }
    if (in.bad()) throw InputError(path, 0, "cannot read the file");
    return text;
}

const tinyxml2::XMLElement& parseDocument(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file,
                                          const char* root_name) {
    const std::string expected = "<" + std::string(root_name) + ">";
    // tinyxml2 would stop at the first NUL and report something misleading.
    if (text.find('\0') != std::string::npos)
        throw InputError(file, 0, "the file contains NUL bytes: it is a binary file, not XML");
    if (blank(text)) throw InputError(file, 0, "the file is empty (expected an " + expected + " document)");

    const tinyxml2::XMLError error = doc.Parse(text.data(), text.size());
    if (error == tinyxml2::XML_ERROR_EMPTY_DOCUMENT)
        throw InputError(file, 0, "the file contains no XML element (expected an " + expected + " document)");
    if (error != tinyxml2::XML_SUCCESS)
        throw InputError(file, doc.ErrorLineNum(), "malformed XML: " + explain(error) + detail(doc));

    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root) throw InputError(file, 0, "the file contains no XML element (expected an " + expected + " document)");
    if (std::strcmp(root->Name(), root_name) != 0)
        fail(file, *root, "the root element must be " + expected + ", not " + tag(*root));
    if (const tinyxml2::XMLElement* second = root->NextSiblingElement())
        fail(file, *second, "a document has one root element; " + tag(*second) + " follows " + tag(*root));
    return *root;
}

std::string tag(const tinyxml2::XMLElement& element) { return "<" + std::string(element.Name()) + ">"; }

void fail(const std::string& file, const tinyxml2::XMLElement& element, const std::string& what) {
    throw InputError(file, element.GetLineNum(), what);
}

void checkAttributes(const std::string& file, const tinyxml2::XMLElement& element, Names known) {
    for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
        if (contains(known, a->Name())) continue;
        const std::string expected =
            known.size() == 0 ? " (it takes no attributes)" : " (known: " + joined(known, "", "") + ")";
        fail(file, element, "unknown attribute '" + std::string(a->Name()) + "' on " + tag(element) + expected);
    }
}

void checkChildren(const std::string& file, const tinyxml2::XMLElement& element, Names known) {
    for (const tinyxml2::XMLNode* n = element.FirstChild(); n; n = n->NextSibling()) {
        if (const tinyxml2::XMLElement* child = n->ToElement()) {
            if (contains(known, child->Name())) continue;
            const std::string expected =
                known.size() == 0 ? " (it takes no child elements)" : " (known: " + joined(known, "<", ">") + ")";
            fail(file, *child, "unknown element " + tag(*child) + " in " + tag(element) + expected);
        }
        if (const tinyxml2::XMLText* text = n->ToText()) {
            if (blank(text->Value())) continue;
            throw InputError(file, text->GetLineNum(),
                             "unexpected text in " + tag(element) + ": '" + excerpt(trimmed(text->Value())) + "'");
        }
        // Comments, and anything else tinyxml2 keeps, carry no data.
    }
}

const tinyxml2::XMLElement& requiredChild(const std::string& file, const tinyxml2::XMLElement& parent,
                                          const char* name) {
    const tinyxml2::XMLElement* child = optionalChild(file, parent, name);
    if (!child) fail(file, parent, "missing element <" + std::string(name) + "> in " + tag(parent));
    return *child;
}

const tinyxml2::XMLElement* optionalChild(const std::string& file, const tinyxml2::XMLElement& parent,
                                          const char* name) {
    const tinyxml2::XMLElement* first = parent.FirstChildElement(name);
    if (!first) return nullptr;
    if (const tinyxml2::XMLElement* second = first->NextSiblingElement(name))
        fail(file, *second,
             "duplicate element " + tag(*second) + " in " + tag(parent) +
                 " (only one is allowed; the first is on line " + std::to_string(first->GetLineNum()) + ")");
    return first;
}

std::vector<const tinyxml2::XMLElement*> children(const tinyxml2::XMLElement& parent, const char* name) {
    std::vector<const tinyxml2::XMLElement*> out;
    for (const tinyxml2::XMLElement* e = parent.FirstChildElement(name); e; e = e->NextSiblingElement(name))
        out.push_back(e);
    return out;
}

bool hasAttribute(const tinyxml2::XMLElement& element, const char* name) {
    return element.FindAttribute(name) != nullptr;
}

std::string requiredString(const std::string& file, const tinyxml2::XMLElement& element, const char* name) {
    const char* v = requiredRaw(file, element, name);
    if (v[0] == '\0') fail(file, element, attributeName(element, name) + " must not be empty");
    return v;
}

std::string optionalString(const std::string& file, const tinyxml2::XMLElement& element, const char* name,
                           const std::string& fallback) {
    const char* v = rawValue(element, name);
    return v ? std::string(v) : fallback;
}

double requiredDouble(const std::string& file, const tinyxml2::XMLElement& element, const char* name) {
    return parseDouble(file, element, name, requiredRaw(file, element, name));
}

double optionalDouble(const std::string& file, const tinyxml2::XMLElement& element, const char* name, double fallback) {
    const char* v = rawValue(element, name);
    return v ? parseDouble(file, element, name, v) : fallback;
}

int requiredInt(const std::string& file, const tinyxml2::XMLElement& element, const char* name) {
    return parseInt(file, element, name, requiredRaw(file, element, name));
}

int optionalInt(const std::string& file, const tinyxml2::XMLElement& element, const char* name, int fallback) {
    const char* v = rawValue(element, name);
    return v ? parseInt(file, element, name, v) : fallback;
}

bool requiredBool(const std::string& file, const tinyxml2::XMLElement& element, const char* name) {
    return parseBool(file, element, name, requiredRaw(file, element, name));
}

bool optionalBool(const std::string& file, const tinyxml2::XMLElement& element, const char* name, bool fallback) {
    const char* v = rawValue(element, name);
    return v ? parseBool(file, element, name, v) : fallback;
}

}  // namespace ankle::xml
