#ifndef OMPL_AATSIPP_IO_SRC_XML_DOCUMENT_H
#define OMPL_AATSIPP_IO_SRC_XML_DOCUMENT_H

#include <optional>
#include <string>

#include <tinyxml2.h>

// Strict access to AA-SIPP-m XML files: every problem becomes a FormatError naming file and line.
namespace ompl_aatsipp::io::detail
{
    class XmlDocument
    {
    public:
        /** Reads and parses the file; its root element must be <root>. */
        explicit XmlDocument(std::string path);
        XmlDocument(const XmlDocument &) = delete;
        XmlDocument &operator=(const XmlDocument &) = delete;

        const std::string &path() const { return path_; }
        const tinyxml2::XMLElement &root() const { return *doc_.RootElement(); }

        [[noreturn]] void fail(const tinyxml2::XMLElement &at, const std::string &detail) const;

        /** The only child element called name, or null; a repeated element is an error. */
        const tinyxml2::XMLElement *find(const tinyxml2::XMLElement &parent, const char *name) const;
        const tinyxml2::XMLElement &require(const tinyxml2::XMLElement &parent, const char *name) const;

        /** Text content of an element as a number, integer, boolean ("true"/"false"/"1"/"0") or trimmed string. */
        double number(const tinyxml2::XMLElement &e) const;
        int integer(const tinyxml2::XMLElement &e) const;
        bool boolean(const tinyxml2::XMLElement &e) const;
        std::string text(const tinyxml2::XMLElement &e) const;

    private:
        std::string path_;
        tinyxml2::XMLDocument doc_;
    };

    /**
     * The attributes of one element, each falling back to a <defaultparameters> element when
     * the element itself lacks it. Errors name the element that holds the offending value.
     */
    class Attributes
    {
    public:
        /** context names the element in messages, e.g. "agent 2". */
        Attributes(const XmlDocument &doc, const tinyxml2::XMLElement &element, std::string context,
                   const tinyxml2::XMLElement *defaults = nullptr);

        bool has(const char *name) const { return lookup(name).value != nullptr; }
        std::optional<std::string> optionalText(const char *name) const;
        std::string text(const char *name) const;
        /** Finite numbers only. */
        std::optional<double> optionalNumber(const char *name) const;
        double number(const char *name) const;
        double number(const char *name, double fallback) const;
        int integer(const char *name) const;
        std::optional<bool> optionalBoolean(const char *name) const;

        [[noreturn]] void fail(const std::string &detail) const;
        /** Fails at the element holding the attribute, quoting its value. */
        [[noreturn]] void failValue(const char *name, const std::string &problem) const;

        const std::string &context() const { return context_; }

    private:
        struct Found
        {
            const char *value = nullptr;
            const tinyxml2::XMLElement *owner = nullptr;
            const std::string *context = nullptr;  // names the owner in messages
        };
        Found lookup(const char *name) const;
        Found require(const char *name) const;
        double parseNumber(const char *name, const Found &f) const;  // finite, or fails naming the attribute

        const XmlDocument &doc_;
        const tinyxml2::XMLElement &element_;
        std::string context_;
        const tinyxml2::XMLElement *defaults_;
    };
}

#endif
