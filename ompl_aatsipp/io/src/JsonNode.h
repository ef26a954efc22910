#ifndef OMPL_AATSIPP_IO_SRC_JSON_NODE_H
#define OMPL_AATSIPP_IO_SRC_JSON_NODE_H

#include <initializer_list>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

// Typed, strict access to a parsed JSON document: every problem becomes a FormatError naming the
// file and the JSON pointer of the offending value.
namespace ompl_aatsipp::io::detail
{
    using Json = nlohmann::ordered_json;

    /** Deepest nesting of objects and arrays a JSON file may have (tinyxml2's bound for XML elements). */
    constexpr int kMaxJsonDepth = 100;

    /**
     * Parses text; malformed JSON is a FormatError at the line of the failure, nesting deeper
     * than kMaxJsonDepth one at its line, and a key repeated in an object one at its JSON pointer.
     */
    Json parseJson(const std::string &text, const std::string &file);

    /** v, for writing; JSON has no NaN or infinity, so those are a ScenarioError naming the field. */
    double finiteForJson(double v, const std::string &field);

    class JsonNode
    {
    public:
        JsonNode(const Json &value, std::string pointer, const std::string &file);

        [[noreturn]] void fail(const std::string &detail) const;
        const Json &value() const { return *value_; }
        const std::string &pointer() const { return pointer_; }
        bool isNull() const { return value_->is_null(); }

        /** Member of an object; missing is an error. */
        JsonNode at(const char *key) const;
        /** Member of an object, or nothing. */
        std::optional<JsonNode> find(const char *key) const;
        /** Element of an array. */
        JsonNode at(std::size_t index) const;
        /** Number of elements of an array. */
        std::size_t size() const;
        /** The value must be an object with no keys other than these. */
        void allowOnly(std::initializer_list<const char *> keys) const;

        double number() const;  ///< finite
        int integer() const;
        std::uint64_t unsignedInteger() const;
        bool boolean() const;
        std::string string() const;

        /** Checks "format" and "version" of a document's top level. */
        void requireHeader(const std::string &format, int version) const;

    private:
        [[noreturn]] void wrongType(const char *expected) const;
        void requireObject() const;

        const Json *value_;
        std::string pointer_;
        const std::string *file_;
    };
}

#endif
